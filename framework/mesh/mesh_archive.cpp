#include "framework/mesh/mesh_archive.hpp"

#include "framework/io/binary_io.hpp"

namespace xefg {

namespace {

void put_index_groups(std::ostream& out, const std::map<std::string, std::vector<Index>>& groups) {
  binary::put(out, static_cast<std::uint64_t>(groups.size()));
  for (const auto& [name, items] : groups) binary::put_string(out, name), binary::put_vector(out, items);
}

bool get_index_groups(std::istream& in, std::map<std::string, std::vector<Index>>& groups) {
  std::uint64_t n = 0;
  binary::get(in, n);
  for (std::uint64_t g = 0; in && g < n; ++g) {
    std::string name;
    binary::get_string(in, name);
    binary::get_vector(in, groups[name]);
  }
  return static_cast<bool>(in);
}

}  // namespace

template <int dim>
void put_mesh(std::ostream& out, const Mesh<dim>& mesh) {
  binary::put(out, static_cast<std::int32_t>(dim));
  binary::put(out, static_cast<std::int32_t>(mesh.cell_type));
  binary::put(out, static_cast<std::uint64_t>(mesh.nodes.size()));
  for (const Vec<dim>& x : mesh.nodes) binary::put_array(out, x.data(), dim);
  binary::put_vector(out, mesh.connectivity);
  binary::put(out, static_cast<std::uint64_t>(mesh.boundaries.size()));
  for (const auto& [name, facets] : mesh.boundaries) {
    binary::put_string(out, name);
    binary::put(out, static_cast<std::uint64_t>(facets.size()));
    for (const BoundaryFacet& f : facets) binary::put(out, f.cell), binary::put(out, static_cast<std::int32_t>(f.face));
  }
  put_index_groups(out, mesh.node_sets);
  put_index_groups(out, mesh.regions);
}

template <int dim>
Mesh<dim> get_mesh(std::istream& in) {
  Mesh<dim> mesh;
  std::int32_t d = 0, type = 0;
  std::uint64_t n = 0;
  binary::get(in, d), binary::get(in, type), binary::get(in, n);
  if (!in || d != dim || n > binary::max_record_length) {
    in.setstate(std::ios::failbit);
    return mesh;
  }
  mesh.cell_type = static_cast<CellType>(type);
  mesh.nodes.resize(static_cast<std::size_t>(n));
  for (Vec<dim>& x : mesh.nodes) binary::get(in, x);
  binary::get_vector(in, mesh.connectivity);
  binary::get(in, n);
  for (std::uint64_t b = 0; in && b < n; ++b) {
    std::string name;
    binary::get_string(in, name);
    std::uint64_t m = 0;
    binary::get(in, m);
    if (!in || m > binary::max_record_length) break;
    auto& facets = mesh.boundaries[name];
    facets.resize(static_cast<std::size_t>(m));
    for (BoundaryFacet& f : facets) {
      std::int32_t face = 0;
      binary::get(in, f.cell), binary::get(in, face);
      f.face = face;
    }
  }
  if (in) get_index_groups(in, mesh.node_sets);
  if (in) get_index_groups(in, mesh.regions);
  return mesh;
}

template void put_mesh<2>(std::ostream&, const Mesh<2>&);
template void put_mesh<3>(std::ostream&, const Mesh<3>&);
template Mesh<2> get_mesh<2>(std::istream&);
template Mesh<3> get_mesh<3>(std::istream&);

}  // namespace xefg
