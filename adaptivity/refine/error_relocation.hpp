// R-refinement of a triangle mesh at a fixed node count: the nodes move towards the error so that
// the indicator is equidistributed (every cell carrying the same η_K²). A method of order p has
// η_K² ≈ C_K |K|^(p+1) in 2D, so the equidistributing cell size is h*_K ∝ C_K^(−1/(2(p+1))).
// Each sweep moves every free node a fraction ω of the way to the w-weighted centroid of its
// cell patch, Σ w_K |K| c_K / Σ w_K |K| (a weighted Lloyd step on the dual; Huang & Russell
// 2011, ch. 6). At rest a node balances w |K| × (lever ~ h) over its patch, w h³ = const, so the
// weight w_K = C_K^(3/(2(p+1))) ∝ h*_K^(−3) puts the sizes at h*. The weight is a fixed function
// of space (its value per cell is kept while the cells move); a relocation is `sweeps` sweeps
// and the adaptive loop repeats it each cycle with the new indicator.
// Invariants of the result: connectivity, boundary groups, regions and node sets unchanged; every
// triangle keeps its orientation and a shape quality of at least min(`min_quality`, its initial
// one) (a sweep that would break it is retried with half the step, and the node stays where it
// is after five halvings); corners, single-node sets and nodes on region interfaces stay fixed;
// boundary nodes slide along their straight boundary line; T6 midside nodes stay at their edge's
// midpoint.
#pragma once

#include <span>

#include "framework/mesh/mesh.hpp"

namespace xefg {

struct RelocationOptions {
  int order = 1;                   ///< p of the method (the weight exponent 3/(2(p+1)))
  int sweeps = 200;                ///< smoothing sweeps per relocation (Jacobi: the moves spread a node per sweep)
  double relaxation = 0.5;         ///< ω: the fraction of the way to the weighted centroid per sweep
  double max_density_ratio = 1e6;  ///< the weight is clipped to [max/ratio, max] (grading)
  double min_quality = 0.15;       ///< triangle quality 4√3|K| / Σ|e|² (1: equilateral) kept
};

struct RelocationReport {
  double max_move = 0.0;    ///< the largest node displacement, in units of the mesh's size
  Index fixed_nodes = 0;    ///< corners, node sets and interfaces
  Index sliding_nodes = 0;  ///< boundary nodes moved along their boundary line
  double min_quality = 1.0;
};

/// The mesh with its nodes moved by `options.sweeps` sweeps; cell_eta2 has one entry per cell.
/// InputError for a non-triangle mesh.
Mesh<2> relocate_nodes(const Mesh<2>& mesh, std::span<const double> cell_eta2, const RelocationOptions& options,
                       RelocationReport* report = nullptr);

/// The shape quality 4√3|K| / (|e₀|² + |e₁|² + |e₂|²) of a triangle (signed: negative if the
/// corners are clockwise).
double triangle_quality(const Vec<2>& a, const Vec<2>& b, const Vec<2>& c);

}  // namespace xefg
