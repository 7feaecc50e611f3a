// NLopt design tools (placeholder until written).
#include "common.hpp"
