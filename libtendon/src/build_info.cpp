// tendon_build_info: the versions this copy of libtendon was built with, for
// the reports' provenance block ("how this was made"). Eigen's and Ipopt's
// come from their headers at compile time, NLopt's from the linked library.
#include "tendon/tendon.h"
#include "version.h"

#include <Eigen/Core>
#include <nlopt.h>

#include <string>

#if __has_include(<IpoptConfig.h>)
#  include <IpoptConfig.h>
#elif __has_include(<coin/IpoptConfig.h>)
#  include <coin/IpoptConfig.h>
#endif
#ifndef IPOPT_VERSION
#  define IPOPT_VERSION "unknown"
#endif

namespace {

#define TENDON_STR2(x) #x
#define TENDON_STR(x) TENDON_STR2(x)

std::string make_build_info() {
    int major = 0, minor = 0, bugfix = 0;
    nlopt_version(&major, &minor, &bugfix);
    std::string s = "libtendon=" TENDON_VERSION_STRING;
    s += ";eigen=" TENDON_STR(EIGEN_WORLD_VERSION) "." TENDON_STR(EIGEN_MAJOR_VERSION) "."
         TENDON_STR(EIGEN_MINOR_VERSION);
    s += ";ipopt=" IPOPT_VERSION;
    s += ";nlopt=" + std::to_string(major) + "." + std::to_string(minor) + "." +
         std::to_string(bugfix);
    return s;
}

}  // namespace

TENDON_API const char *tendon_build_info(void) {
    static const std::string info = make_build_info();  // thread-safe initialisation
    return info.c_str();
}
