#include "meshfree/sph/block_placement_checks.hpp"

#include <algorithm>
#include <sstream>

#include "meshfree/search/cell_list.hpp"

namespace xefg {

namespace {

template <int dim>
std::string lattice_point_text(const Vec<dim>& x) {
  std::ostringstream out;
  out << "(" << x.transpose() << ")";
  return out.str();
}

/// Two blocks whose volumes overlap put two lattices into one volume (twice the mass there). A
/// point of one lattice is at most √dim/2 d0 (0.87 d0 in 3D) from the nearest of another
/// lattice of spacing d0, so particles of different blocks closer than this fraction of d0 mean
/// overlapping volumes; blocks that only touch keep their particles d0 apart.
constexpr double block_overlap_fraction = 0.9;

/// The round-off allowed where cells of two lattices touch (lattice points are lo + (k + ½) d).
constexpr double cell_overlap_tolerance = 1e-9;

}  // namespace

/// InputError naming both blocks and the place when two blocks overlap (a fluid box reaching
/// into a wall, two bodies placed into each other).
template <int dim>
void check_no_overlap(const std::vector<Vec<dim>>& x, const std::vector<std::size_t>& block_of,
                      const std::vector<Parameters>& blocks, const std::vector<double>& spacing) {
  const auto [smallest, largest] = std::minmax_element(spacing.begin(), spacing.end());
  const bool one_spacing = x.empty() || *smallest == *largest;
  const double d_max = x.empty() ? 0.0 : *largest;
  const double reach = one_spacing ? block_overlap_fraction * d_max : d_max;
  CellList<dim> cells(x, reach);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double d_i = spacing[i], box = one_spacing ? reach : 0.5 * (d_i + d_max);
    cells.for_each_in_box(x[i].array() - box, x[i].array() + box, [&](Index j) {
      const auto uj = static_cast<std::size_t>(j);
      if (uj <= i || block_of[uj] == block_of[i]) return;
      const double d_j = spacing[uj], r = (x[i] - x[uj]).norm();
      std::ostringstream why;
      if (d_i == d_j) {
        if (r >= block_overlap_fraction * d_i) return;
        why << "overlaps block[" << block_of[i] << "]: particles " << lattice_point_text<dim>(x[i]) << " and "
            << lattice_point_text<dim>(x[uj]) << " are " << r / d_i << " d0 apart (less than " << block_overlap_fraction
            << " d0: the volumes overlap); a fluid or solid must not reach into a wall or another body";
      } else {
        // Lattices of different spacings: the particles' cells (cubes of side d about them)
        // may share faces, not volume.
        const double touching = 0.5 * (d_i + d_j) * (1.0 - cell_overlap_tolerance);
        if (((x[i] - x[uj]).cwiseAbs().array() >= touching).any()) return;
        why << "overlaps block[" << block_of[i] << "]: the cells of particles " << lattice_point_text<dim>(x[i])
            << " (spacing " << d_i << " m) and " << lattice_point_text<dim>(x[uj]) << " (spacing " << d_j
            << " m) share volume (closer than (d_i + d_j)/2 along every axis); blocks of different spacings must "
            << "meet on cell faces (cut the finer block by the coarser one's cells)";
      }
      blocks[block_of[uj]].fail(blocks[block_of[uj]].has("spacing") ? "spacing" : "box", why.str());
    });
  }
}

/// Mirror ghosts stand for the other side of each symmetry plane, so every particle must lie
/// strictly on one side of it, the same for all blocks: a block through a plane (no `keep`
/// cutting it there) would meet its own mirror image.
template <int dim>
void check_symmetry_sides(const std::vector<Vec<dim>>& x, const std::vector<std::size_t>& block_of,
                          const std::vector<Parameters>& blocks, const std::vector<Parameters>& planes,
                          const std::vector<WallPlane>& symmetry) {
  for (std::size_t j = 0; j < symmetry.size(); ++j) {
    const Vec<dim> n = symmetry[j].normal.template head<dim>().normalized();
    const Vec<dim> point = symmetry[j].point.template head<dim>();
    const auto side = [&](std::size_t i) { return (x[i] - point).dot(n) > 0.0 ? 1 : -1; };
    const auto on_plane = [&](std::size_t i) { return (x[i] - point).dot(n) == 0.0; };
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!on_plane(i) && side(i) == side(0)) continue;
      const Parameters& block = blocks[block_of[i]];
      const std::string name = "block[" + std::to_string(block_of[i]) + "]";
      const std::string where =
          lattice_point_text<dim>(x[i]) + (on_plane(i) ? " lies on it"
                                                       : " and " + lattice_point_text<dim>(x[0]) + " (block[" +
                                                             std::to_string(block_of[0]) + "]) lie on either side");
      if (block_of[i] != block_of[0])
        planes[j].fail("point", "puts " + name + " and block[" + std::to_string(block_of[0]) +
                                    "] on different sides of the symmetry plane: particles " + where +
                                    "; the mirror ghosts of one would overlap the other");
      if (block.has("keep"))
        block.fail("keep", "keeps particles on both sides of symmetry plane " + std::to_string(j) + ": " + where +
                               "; keep only the side the plane does not mirror");
      planes[j].fail("point", "cuts " + name + " (no `keep`): particles " + where +
                                  "; the mirror ghosts would sit on the block's own particles. Give the block a "
                                  "`keep` expression for one side (e.g. \"x > 0\"), or move the plane to its edge");
    }
  }
}

/// Along a periodic axis (of some extent) every particle must start inside [periodic_lo,
/// periodic_hi): a box smaller than a block would fold its particles onto each other.
template <int dim>
void check_inside_periodic_box(const std::vector<Vec<dim>>& x, const std::vector<std::size_t>& block_of,
                               const Parameters& sph, const SphOptions& o) {
  for (int k = 0; k < dim; ++k) {
    if (!o.periodic[static_cast<std::size_t>(k)]) continue;
    const double lo = o.periodic_lo[k], hi = o.periodic_hi[k];
    if (!(hi > lo)) continue;  // no extent: periodic_box_problem names it
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (x[i][k] >= lo && x[i][k] < hi) continue;
      std::ostringstream why;
      why.precision(12);
      why << "with periodic_lo makes the periodic box [" << lo << ", " << hi << ") m along axis " << k
          << ", which does not hold block[" << block_of[i] << "]: its particle " << lattice_point_text<dim>(x[i])
          << " lies outside, and the periodic images would fold the block onto itself; the box must hold every block";
      sph.fail(x[i][k] < lo ? "periodic_lo" : "periodic_hi", why.str());
    }
  }
}

template void check_no_overlap<2>(const std::vector<Vec<2>>&, const std::vector<std::size_t>&,
                                  const std::vector<Parameters>&, const std::vector<double>&);
template void check_no_overlap<3>(const std::vector<Vec<3>>&, const std::vector<std::size_t>&,
                                  const std::vector<Parameters>&, const std::vector<double>&);
template void check_symmetry_sides<2>(const std::vector<Vec<2>>&, const std::vector<std::size_t>&,
                                      const std::vector<Parameters>&, const std::vector<Parameters>&,
                                      const std::vector<WallPlane>&);
template void check_symmetry_sides<3>(const std::vector<Vec<3>>&, const std::vector<std::size_t>&,
                                      const std::vector<Parameters>&, const std::vector<Parameters>&,
                                      const std::vector<WallPlane>&);
template void check_inside_periodic_box<2>(const std::vector<Vec<2>>&, const std::vector<std::size_t>&,
                                           const Parameters&, const SphOptions&);
template void check_inside_periodic_box<3>(const std::vector<Vec<3>>&, const std::vector<std::size_t>&,
                                           const Parameters&, const SphOptions&);

}  // namespace xefg
