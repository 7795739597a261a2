// Gmsh keeps global state (one current model), so every use is serialised by a mutex and runs
// between gmsh::initialize and gmsh::finalize. Meshing runs in a child process that writes a
// .msh file, which this process then reads: Gmsh 4.8 throws from inside its OpenMP regions on
// bad geometry (which terminates the process) and can crash on some inputs, and neither may
// take the run down. Gmsh reports most other failures through its logger, so each step checks
// the logger's last error too. A .geo file is a program (Gmsh 4.8 has no option that forbids
// its shell and file commands), so before Gmsh sees one it is scanned, with the files it
// includes, and refused when it runs a command or writes files.
#include "framework/geometry/gmsh_module.hpp"

#include <gmsh.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <string_view>

#include "framework/core/error.hpp"
#include "framework/core/suggest.hpp"
#include "framework/mesh/reference_element.hpp"

namespace xefg {
namespace {

std::mutex gmsh_mutex;

struct GmshSession {
  explicit GmshSession(bool verbose) {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", verbose ? 1 : 0);
    gmsh::logger::start();
  }
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;
  ~GmshSession() {
    try {
      gmsh::logger::stop();
      gmsh::finalize();
    } catch (...) {  // NOLINT(bugprone-empty-catch): nothing to report from a destructor
    }
  }
};

std::string last_gmsh_error() {
  std::string error;
  gmsh::logger::getLastError(error);
  return error;
}

// Runs a Gmsh call; a throw or a logged error becomes an InputError naming the file.
template <class F>
void checked(const std::filesystem::path& file, const char* what, F&& f) {
  std::string error;
  try {
    f();
  } catch (const std::exception& e) {
    error = e.what();
  } catch (const std::string& s) {
    error = s;
  } catch (...) {
    error = "Gmsh failed";
  }
  const std::string logged = last_gmsh_error();
  if (error.empty() && logged.empty()) return;
  std::string message = file.string() + ": gmsh could not " + what;
  if (!logged.empty()) message += ": " + logged;
  if (!error.empty() && error != logged) message += " (" + error + ")";
  throw InputError(message);
}

struct GmshType {
  int code;
  CellType type;
};
constexpr GmshType gmsh_types[] = {{2, CellType::T3}, {9, CellType::T6}, {3, CellType::Q4},  {10, CellType::Q9},
                                   {5, CellType::H8}, {4, CellType::T4}, {11, CellType::T10}};

// Gmsh's local node order where it differs from VTK's: the 10-node tetrahedron numbers its last
// two edges 3-2, 3-1 (Gmsh reference manual, "Node ordering"), VTK 1-3, 2-3. vtk[a] = Gmsh node.
std::vector<int> gmsh_to_vtk(CellType t) {
  if (t == CellType::T10) return {0, 1, 2, 3, 4, 5, 6, 7, 9, 8};
  return {};
}

std::string gmsh_type_name(int code) {
  switch (code) {
    case 1:
      return "2-node line";
    case 2:
      return "3-node triangle (T3)";
    case 3:
      return "4-node quadrangle (Q4)";
    case 4:
      return "4-node tetrahedron (T4)";
    case 5:
      return "8-node hexahedron (H8)";
    case 6:
      return "6-node prism";
    case 7:
      return "5-node pyramid";
    case 8:
      return "3-node line";
    case 9:
      return "6-node triangle (T6)";
    case 10:
      return "9-node quadrangle (Q9)";
    case 11:
      return "10-node tetrahedron (T10)";
    case 16:
      return "8-node quadrangle";
    case 17:
      return "20-node hexahedron";
    default:
      return "element type " + std::to_string(code);
  }
}

// Node permutation that reverses a cell's orientation (VTK order).
std::vector<int> reversal(CellType t) {
  switch (t) {
    case CellType::T3:
      return {0, 2, 1};
    case CellType::T6:
      return {0, 2, 1, 5, 4, 3};
    case CellType::Q4:
      return {0, 3, 2, 1};
    case CellType::Q9:
      return {0, 3, 2, 1, 7, 6, 5, 4, 8};
    case CellType::H8:
      return {0, 3, 2, 1, 4, 7, 6, 5};
    case CellType::T4:
      return {0, 2, 1, 3};
    case CellType::T10:
      return {0, 2, 1, 3, 6, 5, 4, 7, 9, 8};
    default:
      return {};
  }
}

// Sign of the cell's Jacobian at its centre (corner nodes suffice: straight-sided cells).
template <int dim>
double orientation(const Mesh<dim>& mesh, std::span<const Index> c) {
  auto x = [&](int a) { return mesh.nodes[static_cast<std::size_t>(c[static_cast<std::size_t>(a)])]; };
  if constexpr (dim == 2) {
    const Vec<2> a = x(1) - x(0), b = x(2) - x(0);
    return a[0] * b[1] - a[1] * b[0];
  } else if (is_simplex(mesh.cell_type)) {
    return (x(1) - x(0)).cross(x(2) - x(0)).dot(x(3) - x(0));
  } else {
    const Vec<3> d_xi = (x(1) + x(2) + x(5) + x(6)) - (x(0) + x(3) + x(4) + x(7));
    const Vec<3> d_eta = (x(2) + x(3) + x(6) + x(7)) - (x(0) + x(1) + x(4) + x(5));
    const Vec<3> d_zeta = (x(4) + x(5) + x(6) + x(7)) - (x(0) + x(1) + x(2) + x(3));
    return d_xi.cross(d_eta).dot(d_zeta);
  }
}

bool is_mesh_file(const std::filesystem::path& p) {
  return p.extension() == ".msh";
}

std::string physical_name(int d, int tag) {
  std::string name;
  gmsh::model::getPhysicalName(d, tag, name);
  return name.empty() ? std::to_string(tag) : name;
}

// Element type codes present in dimension d.
std::set<int> element_types(int d) {
  std::vector<int> types;
  gmsh::model::mesh::getElementTypes(types, d);
  return {types.begin(), types.end()};
}

template <int dim>
void generate(const GmshOptions& o, CellType wanted) {
  const int order = cell_info(wanted).order;
  const bool quads = wanted == CellType::Q4 || wanted == CellType::Q9;
  if (quads) {
    // Frontal-Delaunay triangles recombined by Blossom (Gmsh 4.8's Frontal-Delaunay for quads,
    // algorithm 8, crashes in its cross-field octree on simple planar faces).
    gmsh::option::setNumber("Mesh.Algorithm", 6);
    gmsh::option::setNumber("Mesh.RecombineAll", 1);
    gmsh::option::setNumber("Mesh.RecombinationAlgorithm", 1);
  }
  if (order == 2) gmsh::option::setNumber("Mesh.SecondOrderIncomplete", 0);
  checked(o.file, "mesh it", [&] { gmsh::model::mesh::generate(dim); });
  if (quads && element_types(2) != std::set<int>{3}) {
    // Blossom left triangles: the full-quad variant (every cell split into quads, half the size).
    gmsh::model::mesh::clear();
    if (o.size > 0.0) gmsh::option::setNumber("Mesh.MeshSizeMax", 2.0 * o.size);
    gmsh::option::setNumber("Mesh.RecombinationAlgorithm", 3);
    checked(o.file, "mesh it with quadrangles", [&] { gmsh::model::mesh::generate(2); });
  }
  if constexpr (dim == 3) {
    // Volumes that the file does not mesh with hexahedra, for a hexahedral method: Gmsh's
    // all-hex subdivision of the tetrahedral mesh (each tetrahedron into four hexahedra), at
    // twice the size so the hex size matches the request. Tetrahedral methods take Gmsh's own.
    const std::set<int> types = element_types(3);
    if (wanted == CellType::H8 && !(types.size() == 1 && *types.begin() == 5)) {
      gmsh::model::mesh::clear();
      if (o.size > 0.0) gmsh::option::setNumber("Mesh.MeshSizeMax", 2.0 * o.size);
      gmsh::option::setNumber("Mesh.SubdivisionAlgorithm", 2);
      checked(o.file, "mesh it with hexahedra", [&] { gmsh::model::mesh::generate(3); });
    }
  }
  if (order == 2) checked(o.file, "raise the mesh to order 2", [&] { gmsh::model::mesh::setOrder(2); });
}

// Gmsh's error lines from a child's log ("Error   : ..."), or its last lines.
std::string log_errors(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::string line, errors, last;
  while (std::getline(in, line)) {
    if (line.find("Error") != std::string::npos) errors += (errors.empty() ? "" : "; ") + line;
    last = line;
  }
  return errors.empty() ? last : errors;
}

// Meshes the geometry file into `msh` in a child process (see the top of this file).
template <int dim>
void mesh_in_child(const GmshOptions& o, CellType wanted, const std::filesystem::path& msh,
                   const std::filesystem::path& log) {
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) throw Error("gmsh: fork failed");
  if (pid == 0) {
    int code = 0;
    if (std::FILE* f = std::fopen(log.c_str(), "w")) {
      dup2(fileno(f), STDOUT_FILENO);
      dup2(fileno(f), STDERR_FILENO);
    }
    try {
      const GmshSession session(true);
      if (o.size > 0.0) gmsh::option::setNumber("Mesh.MeshSizeMax", o.size);
      checked(o.file, "read it", [&] { gmsh::open(o.file.string()); });
      if (gmsh::model::getDimension() < dim)
        throw InputError("the geometry is " + std::to_string(gmsh::model::getDimension()) +
                         "-dimensional; the scene's model needs " + std::to_string(dim) + "D");
      generate<dim>(o, wanted);
      checked(o.file, "write the mesh", [&] { gmsh::write(msh.string()); });
    } catch (const std::exception& e) {
      std::fprintf(stderr, "Error   : %s\n", e.what());
      code = 2;
    }
    std::fflush(stdout);
    std::fflush(stderr);
    _exit(code);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (o.verbose) {
    std::ifstream in(log);
    std::cerr << in.rdbuf();
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && std::filesystem::exists(msh)) return;
  std::string why = log_errors(log);
  if (WIFSIGNALED(status))
    why += (why.empty() ? "" : "; ") + std::string("Gmsh crashed (signal ") + std::to_string(WTERMSIG(status)) + ")";
  throw InputError(o.file.string() + ": gmsh could not mesh it: " + why);
}

// The .geo commands that run programs or touch files other than the mesh.
bool is_forbidden_geo_command(std::string_view word) {
  static const std::set<std::string_view> forbidden = {"SystemCall", "NonBlockingSystemCall",
                                                       "System",     "Shell",
                                                       "OnelabRun",  "DeleteFile",
                                                       "RenameFile", "CreateDir",
                                                       "CreateFile", "Save",
                                                       "Print"};
  return forbidden.count(word) != 0;
}

// Refuses a .geo file (and the .geo files it includes or merges) that runs shell commands or
// writes files: InputError naming the file, line and command. depth bounds an include cycle.
void refuse_active_geo(const std::filesystem::path& file, int depth = 0) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream contents;
  contents << in.rdbuf();
  const std::string text = contents.str();
  int line = 1;
  const auto refuse = [&](const std::string& why) {
    throw InputError(shown(file.string()) + ":" + std::to_string(line) + ": " + why +
                     "; xefg refuses .geo files that run commands or write files (a scene never executes code)");
  };
  if (depth > 16) refuse("Include/Merge nested more than 16 deep");
  std::string previous;        // the last word, for Include/Merge/Printf
  int printf_depth = -1;       // paren depth inside a Printf(...) statement, -1 outside one
  bool printf_closed = false;  // Printf's parentheses are closed: a '>' next redirects it
  for (std::size_t k = 0; k < text.size();) {
    const char c = text[k];
    if (c == '\n') ++line;
    if (c == '/' && k + 1 < text.size() && text[k + 1] == '/') {
      k = text.find('\n', k);
      if (k == std::string::npos) break;
      continue;
    }
    if (c == '/' && k + 1 < text.size() && text[k + 1] == '*') {
      const std::size_t end = text.find("*/", k + 2);
      const std::size_t stop = end == std::string::npos ? text.size() : end + 2;
      line += static_cast<int>(std::count(text.begin() + static_cast<std::ptrdiff_t>(k),
                                          text.begin() + static_cast<std::ptrdiff_t>(stop), '\n'));
      k = stop;
      continue;
    }
    if (c == '"') {
      std::string literal;
      for (++k; k < text.size() && text[k] != '"'; ++k) {
        if (text[k] == '\\' && k + 1 < text.size()) ++k;
        if (text[k] == '\n') ++line;
        literal += text[k];
      }
      ++k;
      if (previous == "Include" || (previous == "Merge" && std::filesystem::path(literal).extension() == ".geo"))
        refuse_active_geo(file.parent_path() / literal, depth + 1);
      previous = "\"";
      continue;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      std::size_t end = k;
      while (end < text.size() && (std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '_')) ++end;
      const std::string word = text.substr(k, end - k);
      if (is_forbidden_geo_command(word)) refuse("the Gmsh command '" + word + "' runs a program or writes files");
      if (word == "Printf") {
        printf_depth = 0;
        printf_closed = false;
      }
      previous = word;
      k = end;
      continue;
    }
    if (!std::isspace(static_cast<unsigned char>(c))) {
      if ((previous == "Include" || previous == "Merge") && c != '"')
        refuse("'" + previous + "' with a computed file name cannot be checked; give the name as a string");
      if (printf_depth >= 0) {
        if (c == '(') ++printf_depth;
        if (c == ')' && --printf_depth == 0) printf_closed = true;
        if (c == '>' && printf_closed) refuse("'Printf' redirected with '>' writes a file");
        if (c == ';') printf_depth = -1;
      }
      previous = std::string(1, c);
    }
    ++k;
  }
}

}  // namespace

template <int dim>
Mesh<dim> mesh_with_gmsh(const GmshOptions& o, CellType wanted) {
  if (!std::filesystem::is_regular_file(o.file))
    throw InputError(o.file.string() + ": no such file (geometry.file; relative paths are relative to the scene)");
  const std::lock_guard lock(gmsh_mutex);
  std::filesystem::path msh = o.file;
  const auto scratch =
      std::filesystem::temp_directory_path() / ("xefg-gmsh-" + std::to_string(getpid()) + "-" + o.file.stem().string());
  struct Cleanup {
    std::filesystem::path dir;
    ~Cleanup() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  } cleanup{scratch};
  if (!is_mesh_file(o.file)) {
    refuse_active_geo(o.file);
    std::filesystem::create_directories(scratch);
    msh = scratch / "mesh.msh";
    mesh_in_child<dim>(o, wanted, msh, scratch / "gmsh.log");
  }
  const GmshSession session(o.verbose);
  checked(o.file, "read it", [&] { gmsh::open(msh.string()); });
  // Cells: every element of dimension dim, by entity (for the regions).
  const std::set<int> types = element_types(dim);
  int code = -1;
  for (const GmshType& g : gmsh_types)
    if (g.type == wanted) code = g.code;
  if (types.empty())
    throw InputError(o.file.string() + ": the mesh has no " + std::to_string(dim) + "D elements" +
                     (is_mesh_file(o.file) ? "" : " (did Gmsh mesh the geometry? " + last_gmsh_error() + ")"));
  if (types.size() != 1 || *types.begin() != code) {
    std::string found;
    for (const int t : types) found += (found.empty() ? "" : ", ") + gmsh_type_name(t);
    throw InputError(o.file.string() + ": the method needs " + std::string(cell_info(wanted).name) +
                     " cells, but the mesh has " + found +
                     (is_mesh_file(o.file)
                          ? "; mesh the .geo file in the scene instead, or choose a method for these cells"
                          : "; recombination or ordering did not give the wanted cells"));
  }
  Mesh<dim> mesh;
  mesh.cell_type = wanted;
  const int n_per_cell = cell_info(wanted).n_nodes;
  std::vector<std::size_t> cell_node_tags;
  std::vector<std::pair<int, std::size_t>> entity_ranges;  // (entity tag, first cell)
  gmsh::vectorpair entities;
  gmsh::model::getEntities(entities, dim);
  for (const auto& [d, tag] : entities) {
    std::vector<std::size_t> element_tags, node_tags;
    gmsh::model::mesh::getElementsByType(code, element_tags, node_tags, tag);
    entity_ranges.emplace_back(tag, cell_node_tags.size() / static_cast<std::size_t>(n_per_cell));
    cell_node_tags.insert(cell_node_tags.end(), node_tags.begin(), node_tags.end());
  }
  // Nodes: those the cells use, in ascending tag order.
  std::vector<std::size_t> used(cell_node_tags);
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  if (used.size() > o.max_nodes)
    throw InputError(o.file.string() + ": " + std::to_string(used.size()) + " nodes exceed the limit of " +
                     std::to_string(o.max_nodes) + "; increase geometry.size");
  std::map<std::size_t, Index> index_of;
  for (std::size_t i = 0; i < used.size(); ++i) index_of.emplace(used[i], static_cast<Index>(i));
  {
    std::vector<std::size_t> tags;
    std::vector<double> coord, param;
    gmsh::model::mesh::getNodes(tags, coord, param, -1, -1, true, false);
    mesh.nodes.assign(used.size(), Vec<dim>::Zero());
    for (std::size_t i = 0; i < tags.size(); ++i) {
      const auto it = index_of.find(tags[i]);
      if (it == index_of.end()) continue;
      for (int k = 0; k < dim; ++k)
        mesh.nodes[static_cast<std::size_t>(it->second)][k] = coord[3 * i + static_cast<std::size_t>(k)];
    }
  }
  mesh.connectivity.reserve(cell_node_tags.size());
  const std::vector<int> to_vtk = gmsh_to_vtk(wanted);
  for (std::size_t k = 0; k < cell_node_tags.size(); ++k) {
    const std::size_t a = k % static_cast<std::size_t>(n_per_cell);
    const std::size_t from = to_vtk.empty() ? k : k - a + static_cast<std::size_t>(to_vtk[a]);
    mesh.connectivity.push_back(index_of.at(cell_node_tags[from]));
  }
  const std::vector<int> flip = reversal(wanted);
  std::vector<Index> tmp(static_cast<std::size_t>(n_per_cell));
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    const auto nodes = mesh.cell_nodes(c);
    if (orientation<dim>(mesh, nodes) >= 0.0) continue;
    for (int a = 0; a < n_per_cell; ++a)
      tmp[static_cast<std::size_t>(a)] = nodes[static_cast<std::size_t>(flip[static_cast<std::size_t>(a)])];
    std::copy(tmp.begin(), tmp.end(), mesh.connectivity.begin() + static_cast<std::ptrdiff_t>(c) * n_per_cell);
  }

  // Regions: physical groups of dimension dim.
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, dim);
  for (const auto& [d, group] : groups) {
    std::vector<int> members;
    gmsh::model::getEntitiesForPhysicalGroup(d, group, members);
    auto& cells = mesh.regions[physical_name(d, group)];
    for (std::size_t e = 0; e < entity_ranges.size(); ++e) {
      if (std::find(members.begin(), members.end(), entity_ranges[e].first) == members.end()) continue;
      const std::size_t end =
          e + 1 < entity_ranges.size() ? entity_ranges[e + 1].second : static_cast<std::size_t>(mesh.n_cells());
      for (std::size_t c = entity_ranges[e].second; c < end; ++c) cells.push_back(static_cast<Index>(c));
    }
  }

  // Boundary groups: exterior faces (those of one cell only), keyed by their sorted corners.
  const CellType ft = face_type(wanted);
  const int n_face_corners = cell_info(ft).n_vertices;
  using Key = std::array<Index, 4>;
  auto key_of = [&](auto&& corner) {
    Key k{-1, -1, -1, -1};
    for (int a = 0; a < n_face_corners; ++a) k[static_cast<std::size_t>(a)] = corner(a);
    // Unused slots stay −1 and sort first, so the whole key can be sorted.
    std::sort(k.begin(), k.end());
    return k;
  };
  std::map<Key, std::pair<BoundaryFacet, int>> faces;
  const int n_faces = cell_info(wanted).n_faces;
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    const auto nodes = mesh.cell_nodes(c);
    for (int f = 0; f < n_faces; ++f) {
      const auto local = face_nodes(wanted, f);
      const Key k = key_of([&](int a) { return nodes[static_cast<std::size_t>(local[static_cast<std::size_t>(a)])]; });
      auto [it, inserted] = faces.try_emplace(k, BoundaryFacet{c, f}, 0);
      ++it->second.second;
    }
  }
  gmsh::model::getPhysicalGroups(groups, dim - 1);
  for (const auto& [d, group] : groups) {
    std::vector<int> members;
    gmsh::model::getEntitiesForPhysicalGroup(d, group, members);
    const std::string name = physical_name(d, group);
    auto& facets = mesh.boundaries[name];
    for (const int entity : members) {
      std::vector<int> element_types_of;
      std::vector<std::vector<std::size_t>> element_tags, node_tags;
      gmsh::model::mesh::getElements(element_types_of, element_tags, node_tags, d, entity);
      for (std::size_t t = 0; t < element_types_of.size(); ++t) {
        // Nodes per element from the lists themselves (getElementProperties would build Gmsh's
        // polynomial basis, with its own Eigen instantiations, for a number the lists hold).
        if (element_tags[t].empty()) continue;
        const auto n_nodes = static_cast<int>(node_tags[t].size() / element_tags[t].size());
        for (std::size_t e = 0; e + static_cast<std::size_t>(n_nodes) <= node_tags[t].size();
             e += static_cast<std::size_t>(n_nodes)) {
          bool known = true;
          const Key k = key_of([&](int a) {
            const auto it = index_of.find(node_tags[t][e + static_cast<std::size_t>(a)]);
            if (it == index_of.end()) known = false;
            return it == index_of.end() ? Index{-1} : it->second;
          });
          if (!known) continue;
          const auto it = faces.find(k);
          if (it != faces.end() && it->second.second == 1) facets.push_back(it->second.first);
        }
      }
    }
    if (facets.empty()) mesh.boundaries.erase(name);
  }
  for (const auto& [name, facets] : mesh.boundaries) mesh.node_sets[name] = mesh.boundary_nodes(name);
  // Named points: physical groups of dimension 0.
  gmsh::model::getPhysicalGroups(groups, 0);
  for (const auto& [d, group] : groups) {
    std::vector<int> members;
    gmsh::model::getEntitiesForPhysicalGroup(d, group, members);
    auto& set = mesh.node_sets[physical_name(d, group)];
    for (const int entity : members) {
      std::vector<std::size_t> tags;
      std::vector<double> coord, param;
      gmsh::model::mesh::getNodes(tags, coord, param, 0, entity, false, false);
      for (const std::size_t t : tags)
        if (const auto it = index_of.find(t); it != index_of.end()) set.push_back(it->second);
    }
  }
  return mesh;
}

}  // namespace xefg

// The module's one entry point (dlsym-ed by gmsh_mesh.cpp).
extern "C" __attribute__((visibility("default"))) const xefg::GmshModule* xefg_gmsh_module() {
  static const xefg::GmshModule module{&xefg::mesh_with_gmsh<2>, &xefg::mesh_with_gmsh<3>};
  return &module;
}
