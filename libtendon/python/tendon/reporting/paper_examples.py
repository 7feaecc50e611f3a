"""The paper's two examples as the paper report shows them: what follows from
the library's results (Gram matrices, tendon speeds round the unit circle,
facet distances h_i, labels of the vertices) and their comparison with the
values printed in the paper (``reports/reference/paper_examples.json``)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..design_file import Design
from ..ellipsoid import Ellipsoid, Isotropy, isotropy, velocity_ellipsoid
from ..kinematics import jacobian
from ..polytope import Polytope

#: Example 2's exact dexterous manipulating velocity, 40 / (3 sqrt 3).
EXACT_V_A = 40 / (3 * np.sqrt(3))
#: Example 2's exact largest fingertip speed, sqrt(800 / 3).
EXACT_V_MAX = np.sqrt(800 / 3)
#: The tendon-speed amplitude of Example 1 with A_k1 for |v| = 1, (4 / sqrt 3) / sqrt 50.
EXACT_K1_AMPLITUDE = 4 / np.sqrt(3) / np.sqrt(50)


def unit_circle_tendon_speeds(A: np.ndarray, J: np.ndarray, points: int) -> tuple[np.ndarray, np.ndarray]:
    """(phi [deg], S): the tendon velocities S = A J^-1 v (m x points) while the
    fingertip velocity v = (cos phi, sin phi) turns once round the unit circle."""
    phi = np.linspace(0.0, 360.0, points)
    V = np.vstack([np.cos(np.radians(phi)), np.sin(np.radians(phi))])
    return phi, np.asarray(A) @ np.linalg.solve(J, V)


@dataclass(frozen=True)
class AtConfiguration:
    """A design's structure matrix and Jacobian at its configuration, with its
    velocity ellipsoid and isotropy test."""

    A: np.ndarray
    J: np.ndarray
    isotropy: Isotropy
    ellipsoid: Ellipsoid

    @property
    def AtA(self) -> np.ndarray:
        return self.A.T @ self.A

    @property
    def JtJ(self) -> np.ndarray:
        return self.J.T @ self.J

    def amplitudes(self, points: int) -> np.ndarray:
        """Each tendon's largest |speed| round the unit circle of fingertip
        velocities (planar designs), sampled at ``points`` directions."""
        return np.abs(unit_circle_tendon_speeds(self.A, self.J, points)[1]).max(axis=1)


def at_configuration(design: Design) -> AtConfiguration:
    J = jacobian(design.kinematics, design.q)
    return AtConfiguration(design.A, J, isotropy(design.A, J), velocity_ellipsoid(design.A, J))


def match_to_printed(computed: np.ndarray, printed: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Pair each printed vertex with the nearest computed one, one to one
    (greedy on the globally smallest distances). Returns, per printed vertex,
    the computed index (-1 when there are fewer computed vertices) and the
    distance (nan when unmatched)."""
    C = np.asarray(computed, dtype=float).reshape(-1, np.shape(printed)[1])
    Pr = np.asarray(printed, dtype=float)
    dist = np.linalg.norm(Pr[:, None, :] - C[None, :, :], axis=2)
    idx = np.full(len(Pr), -1)
    out = np.full(len(Pr), np.nan)
    free_p, free_c = set(range(len(Pr))), set(range(len(C)))
    for flat in np.argsort(dist, axis=None):
        k, i = np.unravel_index(flat, dist.shape)
        if k in free_p and i in free_c:
            idx[k], out[k] = i, dist[k, i]
            free_p.discard(k)
            free_c.discard(i)
    return idx, out


@dataclass(frozen=True)
class PrintedVertices:
    """The vertices of S_v paired with the printed p1..pk, and those of S_s
    labelled by the vertex of S_v they map to."""

    printed: np.ndarray
    labels: list[str]  #: p1..pk, the printed order
    match: np.ndarray  #: per printed vertex, the computed one (-1: none)
    distance: np.ndarray  #: per printed vertex (nan: none)
    in_paper_order: np.ndarray  #: computed vertices in the printed order (nan rows: none)
    sv_labels: list[str]  #: per computed vertex of S_v ("?": unmatched)
    ss_labels: list[str]  #: per vertex of S_s, its image's label
    ss_order: np.ndarray  #: S_s's vertices sorted by their labels

    @property
    def max_distance(self) -> float:
        return float(np.nanmax(self.distance))

    @property
    def max_coordinate_difference(self) -> float:
        """The largest |computed - printed| of any coordinate."""
        return float(np.nanmax(np.abs(self.in_paper_order - self.printed)))

    def within(self, tol: float) -> bool:
        """Every printed vertex has a computed one within ``tol`` per coordinate
        (distance <= tol sqrt 3)."""
        return bool(np.all(np.nan_to_num(self.distance, nan=np.inf) <= tol * np.sqrt(3)))


def label_vertices(A: np.ndarray, J: np.ndarray, Ss: Polytope, Sv: Polytope,
                   printed: np.ndarray) -> PrintedVertices:
    """Match S_v's vertices to the printed ones and carry the labels over to
    S_s through S_v = M S_s, M = J A_I^-1 (eq. 15)."""
    printed = np.asarray(printed, float)
    labels = [f"p{k + 1}" for k in range(len(printed))]
    match, dist = match_to_printed(Sv.vertices, printed)
    in_order = np.array([Sv.vertices[i] if i >= 0 else [np.nan] * printed.shape[1] for i in match])
    M = J @ np.linalg.inv(np.asarray(A)[list(Ss.independent)])
    ss_to_sv, _ = match_to_printed(Sv.vertices, Ss.vertices @ M.T)
    sv_label = {int(i): labels[k] for k, i in enumerate(match) if i >= 0}
    ss_labels = [sv_label.get(int(j), "?") for j in ss_to_sv]
    sv_labels = [sv_label.get(i, "?") for i in range(len(Sv.vertices))]
    order = np.argsort([labels.index(x) if x in labels else len(labels) for x in ss_labels])
    return PrintedVertices(printed, labels, match, dist, in_order, sv_labels, ss_labels, order)


@dataclass(frozen=True)
class PrintedValue:
    """A computed number beside the one printed in the paper."""

    computed: float
    printed: float

    @property
    def difference(self) -> float:
        return self.computed - self.printed

    def within(self, tol: float) -> bool:
        return abs(self.difference) <= tol


def speeds_against_printed(Sv: Polytope, printed: dict) -> tuple[PrintedValue, PrintedValue]:
    """v_a and v_max of S_v against Example 2's printed values (``printed``:
    the reference file's ``example2``)."""
    return (PrintedValue(Sv.v_a, printed["printed_v_a"]),
            PrintedValue(Sv.v_max, printed["printed_v_max"]))


def facet_pair_distances(A: np.ndarray, J: np.ndarray, s_max: np.ndarray) -> np.ndarray:
    """h_i = s_i0 / ||(A J^-1)_i||: the distance from the origin of the pair of
    facets of S_v = {v : |(A J^-1 v)_i| <= s_i0} that tendon i's limit makes."""
    return np.asarray(s_max, float) / np.linalg.norm(np.asarray(A) @ np.linalg.inv(J), axis=1)


def limit_keeping_va(h: np.ndarray, s_max: np.ndarray, k: int) -> float:
    """The smallest speed limit of tendon ``k`` that leaves v_a = min_i h_i
    unchanged: below it, tendon k's facets come nearer than the others'."""
    others = np.delete(np.asarray(h, float), k)
    return float(s_max[k] * others.min() / h[k])


__all__ = ["EXACT_V_A", "EXACT_V_MAX", "EXACT_K1_AMPLITUDE", "unit_circle_tendon_speeds",
           "AtConfiguration", "at_configuration", "match_to_printed", "PrintedVertices",
           "label_vertices", "PrintedValue", "speeds_against_printed", "facet_pair_distances",
           "limit_keeping_va"]
