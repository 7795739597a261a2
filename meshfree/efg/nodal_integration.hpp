// Nodal integration of meshfree Galerkin methods: one integration point per node L, weight
// A_L = area of Ω_L = V_L ∩ Ω, the node's Voronoi cell clipped to the domain Ω (which may be
// non-convex and have holes; Ω_L may be disconnected).
//   direct   (DNI): gradients ∇φ_I(x_L) at the node — unstable (spurious low-energy modes)
//            and fails the linear patch test; kept to show how it fails.
//   smoothed (SCNI, Chen, Wu, Yoon & You 2001, IJNME 50:435, eq. 27):
//            b̃_I(x_L) = (1/A_L) ∮_{∂Ω_L} φ_I n dΓ  (Gauss points on the cell's boundary),
//            which satisfies the integration constraint exactly: linear patch test to round-off.
// V_L is the intersection of the half-planes of L's Delaunay neighbours (CGAL) and a box
// around Ω: O(N). ∂Ω_L is kept as oriented segments with Ω_L on the left: the pieces of the
// Voronoi edges inside Ω (each stored once and shared, with the same Gauss points, by its two
// cells, so interior terms cancel) and the pieces of ∂Ω inside V_L. A_L = ½ Σ (x_a y_b − x_b y_a)
// over the segments. Invariant (checked): Σ A_L = |Ω| to a relative 1e-10.
#pragma once

#include <memory>

#include "framework/quadrature/quadrature_scheme.hpp"

namespace xefg {

/// A straight segment a → b of a region's boundary, the region on its left.
struct OrientedSegment {
  Vec<2> a = Vec<2>::Zero();
  Vec<2> b = Vec<2>::Zero();
};

class NodalIntegration final : public QuadratureScheme<2> {
 public:
  /// nodes: the approximation's nodes, in the closed domain; boundary: ∂Ω as oriented segments
  /// with Ω on the left, any number of closed loops (outer boundary, holes) in any order.
  NodalIntegration(const std::vector<Vec<2>>& nodes, const std::vector<OrientedSegment>& boundary, bool smoothed,
                   int edge_gauss_points = 2);
  /// On a mesh's nodes with Ω = the mesh (boundary_of); boundary_rule() then serves the mesh's
  /// boundary groups with the cells' own edge points. The mesh must outlive the scheme.
  NodalIntegration(const Mesh<2>& mesh, bool smoothed, int edge_gauss_points = 2);
  /// ∂Ω of a 2D mesh: the cell faces that belong to one cell only (their vertex chords), with
  /// the cell on the left.
  static std::vector<OrientedSegment> boundary_of(const Mesh<2>& mesh);
  /// The mesh facet of each segment of boundary_of(mesh), in the same order.
  static std::vector<BoundaryFacet> boundary_facets_of(const Mesh<2>& mesh);

  [[nodiscard]] Index n_cells() const override { return static_cast<Index>(nodes_.size()); }
  void cell_points(Index c, std::vector<QuadraturePoint<2>>& out) const override;
  void reinit(Index c, const Approximation<2>& approximation, PointValues<2>& pv) const override;
  void cell_support(Index c, const Approximation<2>& approximation, std::vector<Index>& ids) const override;
  [[nodiscard]] std::string name() const override { return smoothed_ ? "scni" : "direct-nodal"; }
  /// The pieces of ∂Ω inside the Voronoi cells, with the same edge rule: boundary integrals
  /// (tractions) on it are consistent with the smoothed gradients, so the linear patch test
  /// holds to round-off.
  [[nodiscard]] std::unique_ptr<QuadratureScheme<2>> boundary_scheme() const;
  /// For the mesh the scheme was built on: one cell per facet of the group holding the edge
  /// points of the Voronoi-cell pieces that lie on it (the very points of the smoothed
  /// gradients; `degree` is not used), with the facet's reference coordinate of each point
  /// along its chord. Another mesh: Gauss on its facets (the default).
  [[nodiscard]] std::unique_ptr<QuadratureScheme<2>> boundary_rule(const Mesh<2>& mesh, const std::string& group,
                                                                   int degree) const override;
  /// Replaces `out` with the boundary of Ω_c as oriented segments (Ω_c on the left).
  void cell_segments(Index c, std::vector<OrientedSegment>& out) const;
  [[nodiscard]] double cell_area(Index c) const { return areas_[static_cast<std::size_t>(c)]; }
  /// |Ω| from the boundary segments.
  [[nodiscard]] double domain_area() const { return domain_area_; }

 private:
  /// A segment of a cell's boundary: segments_[segment], traversed backwards if reversed.
  struct CellSegment {
    Index segment;
    bool reversed;
  };
  template <class F>
  void for_each_edge_point(Index c, F&& f) const;

  std::vector<Vec<2>> nodes_;
  std::vector<OrientedSegment> segments_;  ///< Voronoi-edge pieces and ∂Ω pieces, each stored once
  std::vector<Index> cell_offsets_;        ///< CSR of cell_segments_ by cell
  std::vector<CellSegment> cell_segments_;
  std::vector<Index> boundary_pieces_;  ///< the ∂Ω pieces, indices into segments_
  /// Per ∂Ω piece: the input boundary segment it lies on and its parameter range [t0, t1] there.
  struct PieceSource {
    Index segment;
    double t0, t1;
  };
  std::vector<PieceSource> piece_sources_;
  const Mesh<2>* source_mesh_ = nullptr;       ///< set by the mesh constructor
  std::vector<BoundaryFacet> segment_facets_;  ///< mesh facet of each input boundary segment
  std::vector<double> areas_;
  double domain_area_ = 0.0;
  bool smoothed_;
  ReferenceRule edge_rule_;
};

}  // namespace xefg
