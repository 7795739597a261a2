#include "framework/io/vtk_output.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <ostream>
#include <set>
#include <sstream>
#include <system_error>
#include <utility>

#include "framework/core/error.hpp"
#include "framework/io/atomic_file.hpp"
#include "framework/io/csv_writer.hpp"

namespace xefg {

static_assert(vtk_cell_type::vertex == VTK_VERTEX && vtk_cell_type::line == VTK_LINE &&
              vtk_cell_type::triangle == VTK_TRIANGLE && vtk_cell_type::quad == VTK_QUAD &&
              vtk_cell_type::tetra == VTK_TETRA && vtk_cell_type::hexahedron == VTK_HEXAHEDRON &&
              vtk_cell_type::quadratic_edge == VTK_QUADRATIC_EDGE &&
              vtk_cell_type::quadratic_triangle == VTK_QUADRATIC_TRIANGLE &&
              vtk_cell_type::biquadratic_quad == VTK_BIQUADRATIC_QUAD);

namespace {

std::string vtk_quoted(const std::filesystem::path& path) {
  return "'" + path.string() + "'";
}

// Node count of a fixed-size VTK cell type; nullopt for variable-size and higher-order
// Lagrange/Bezier types, which only need at least one node.
std::optional<std::int64_t> fixed_node_count(int type) {
  switch (type) {
    case VTK_VERTEX:
      return 1;
    case VTK_LINE:
      return 2;
    case VTK_TRIANGLE:
      return 3;
    case VTK_PIXEL:
      return 4;
    case VTK_QUAD:
      return 4;
    case VTK_TETRA:
      return 4;
    case VTK_VOXEL:
      return 8;
    case VTK_HEXAHEDRON:
      return 8;
    case VTK_WEDGE:
      return 6;
    case VTK_PYRAMID:
      return 5;
    case VTK_QUADRATIC_EDGE:
      return 3;
    case VTK_QUADRATIC_TRIANGLE:
      return 6;
    case VTK_QUADRATIC_QUAD:
      return 8;
    case VTK_QUADRATIC_TETRA:
      return 10;
    case VTK_QUADRATIC_HEXAHEDRON:
      return 20;
    case VTK_BIQUADRATIC_QUAD:
      return 9;
    case VTK_TRIQUADRATIC_HEXAHEDRON:
      return 27;
    default:
      return std::nullopt;
  }
}

void check_arrays(const std::vector<VtkDataArray>& arrays, std::size_t n_tuples, const char* kind) {
  std::set<std::string> names;
  for (const auto& a : arrays) {
    if (a.name.empty()) throw Error(std::string("a ") + kind + " array has an empty name");
    if (!names.insert(a.name).second) {
      throw Error(std::string(kind) + " array '" + a.name + "' appears twice");
    }
    if (a.n_components < 1) {
      throw Error(std::string(kind) + " array '" + a.name + "' has " + std::to_string(a.n_components) +
                  " components (need at least 1)");
    }
    const std::size_t expected = n_tuples * static_cast<std::size_t>(a.n_components);
    if (a.values.size() != expected) {
      throw Error(std::string(kind) + " array '" + a.name + "' has " + std::to_string(a.values.size()) +
                  " values, expected " + std::to_string(expected) + " (" + std::to_string(n_tuples) + " tuples × " +
                  std::to_string(a.n_components) + " components)");
    }
  }
}

// Collects the messages VTK would otherwise print to stderr, so they can go into the Error.
class VtkErrorCollector : public vtkCommand {
 public:
  static VtkErrorCollector* New() { return new VtkErrorCollector; }
  void Execute(vtkObject* /*caller*/, unsigned long /*event*/, void* call_data) override {
    if (call_data == nullptr) return;
    if (!message_.empty()) message_ += "; ";
    message_ += essence(static_cast<const char*>(call_data));
  }
  const std::string& message() const { return message_; }

 private:
  // VTK formats "ERROR: In <source>, line <n>\n<Class> (<address>): <what>\n<details>"; the
  // researcher needs only <what>.
  static std::string essence(std::string text) {
    if (text.rfind("ERROR: In ", 0) == 0) {
      const auto eol = text.find('\n');
      text = eol == std::string::npos ? std::string() : text.substr(eol + 1);
    }
    const auto first_line_end = text.find('\n');
    const auto origin_end = text.find("): ");
    if (origin_end != std::string::npos && origin_end < first_line_end) {
      text = text.substr(origin_end + 3);
    }
    text = text.substr(0, text.find('\n'));
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text;
  }

  std::string message_;
};

// vtkErrorCode::GetStringFromErrorCode lives in VTK::CommonMisc, which the framework does not
// link; the enum itself is header-only.
std::string error_code_text(unsigned long error_code) {
  if (error_code < vtkErrorCode::FirstVTKErrorCode) {  // a system errno
    return std::strerror(static_cast<int>(error_code));
  }
  switch (error_code) {
    case vtkErrorCode::FileNotFoundError:
      return "file not found";
    case vtkErrorCode::CannotOpenFileError:
      return "cannot open file";
    case vtkErrorCode::UnrecognizedFileTypeError:
      return "unrecognized file type";
    case vtkErrorCode::PrematureEndOfFileError:
      return "premature end of file";
    case vtkErrorCode::FileFormatError:
      return "file format error";
    case vtkErrorCode::NoFileNameError:
      return "no file name";
    case vtkErrorCode::OutOfDiskSpaceError:
      return "out of disk space";
    default:
      return "VTK error code " + std::to_string(error_code);
  }
}

std::string vtk_failure(unsigned long error_code, const VtkErrorCollector& errors,
                        const VtkErrorCollector& pipeline_errors) {
  std::string reason = errors.message();
  if (reason.empty() && error_code != vtkErrorCode::NoError) reason = error_code_text(error_code);
  if (reason.empty()) reason = pipeline_errors.message();
  return reason.empty() ? "VTK reported a failure without a message" : reason;
}

vtkNew<vtkDoubleArray> to_vtk(const VtkDataArray& a) {
  vtkNew<vtkDoubleArray> out;
  out->SetName(a.name.c_str());
  out->SetNumberOfComponents(a.n_components);
  out->SetNumberOfTuples(static_cast<vtkIdType>(a.values.size() / a.n_components));
  std::copy(a.values.begin(), a.values.end(), out->GetPointer(0));
  return out;
}

std::vector<VtkDataArray> from_vtk(vtkFieldData* data, vtkIdType n_tuples) {
  std::vector<VtkDataArray> out;
  if (data == nullptr) return out;
  for (int k = 0; k < data->GetNumberOfArrays(); ++k) {
    vtkDataArray* a = data->GetArray(k);  // nullptr for non-numeric arrays, which are skipped
    if (a == nullptr) continue;
    VtkDataArray array;
    array.name = a->GetName() != nullptr ? a->GetName() : "";
    array.n_components = a->GetNumberOfComponents();
    const vtkIdType n = std::min(n_tuples, a->GetNumberOfTuples());
    array.values.reserve(static_cast<std::size_t>(n * array.n_components));
    for (vtkIdType t = 0; t < n; ++t) {
      for (int c = 0; c < array.n_components; ++c) array.values.push_back(a->GetComponent(t, c));
    }
    out.push_back(std::move(array));
  }
  return out;
}

vtkNew<vtkUnstructuredGrid> to_vtk(const VtkGrid& grid) {
  const auto n_points = static_cast<vtkIdType>(grid.n_points());
  const auto n_cells = static_cast<vtkIdType>(grid.n_cells());

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n_points);
  for (vtkIdType i = 0; i < n_points; ++i) points->SetPoint(i, grid.points[i].data());

  vtkNew<vtkUnsignedCharArray> types;
  types->SetNumberOfValues(n_cells);
  for (vtkIdType c = 0; c < n_cells; ++c) {
    types->SetValue(c, static_cast<unsigned char>(grid.cell_types[c]));
  }
  vtkNew<vtkTypeInt64Array> offsets;
  if (grid.offsets.empty()) {
    offsets->InsertNextValue(0);
  } else {
    offsets->SetNumberOfValues(static_cast<vtkIdType>(grid.offsets.size()));
    std::copy(grid.offsets.begin(), grid.offsets.end(), offsets->GetPointer(0));
  }
  vtkNew<vtkTypeInt64Array> connectivity;
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(grid.connectivity.size()));
  std::copy(grid.connectivity.begin(), grid.connectivity.end(), connectivity->GetPointer(0));
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets.Get(), connectivity.Get());

  vtkNew<vtkUnstructuredGrid> out;
  out->SetPoints(points);
  out->SetCells(types, cells);
  for (const auto& a : grid.point_data) out->GetPointData()->AddArray(to_vtk(a));
  for (const auto& a : grid.cell_data) out->GetCellData()->AddArray(to_vtk(a));
  return out;
}

// XML attribute value: & < > " escaped.
std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

void VtkGrid::add_cell(int vtk_type, const std::vector<std::int64_t>& nodes) {
  if (offsets.empty()) offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
  cell_types.push_back(vtk_type);
  connectivity.insert(connectivity.end(), nodes.begin(), nodes.end());
  offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
}

void check_vtk_grid(const VtkGrid& grid) {
  const std::size_t n_cells = grid.n_cells();
  const auto n_points = static_cast<std::int64_t>(grid.n_points());
  const auto n_connectivity = static_cast<std::int64_t>(grid.connectivity.size());
  if (!(grid.offsets.empty() && n_cells == 0) && grid.offsets.size() != n_cells + 1) {
    throw Error("offsets has " + std::to_string(grid.offsets.size()) + " entries for " + std::to_string(n_cells) +
                " cells (need n_cells + 1)");
  }
  if (!grid.offsets.empty()) {
    if (grid.offsets.front() != 0) {
      throw Error("offsets must start at 0, not " + std::to_string(grid.offsets.front()));
    }
    if (grid.offsets.back() != n_connectivity) {
      throw Error("offsets end at " + std::to_string(grid.offsets.back()) + " but connectivity has " +
                  std::to_string(n_connectivity) + " entries");
    }
  } else if (n_connectivity != 0) {
    throw Error("connectivity has " + std::to_string(n_connectivity) + " entries but there are no cells");
  }
  for (std::size_t c = 0; c < n_cells; ++c) {
    const int type = grid.cell_types[c];
    const std::string cell = "cell " + std::to_string(c) + " (VTK type " + std::to_string(type) + ")";
    if (type <= VTK_EMPTY_CELL || type >= VTK_NUMBER_OF_CELL_TYPES) {
      throw Error(cell + ": not a VTK cell type id");
    }
    if (type == VTK_POLYHEDRON) throw Error(cell + ": polyhedra (face streams) are not supported");
    const std::int64_t begin = grid.offsets[c];
    const std::int64_t end = grid.offsets[c + 1];
    if (end < begin || end > n_connectivity) {
      throw Error(cell + ": offsets " + std::to_string(begin) + " to " + std::to_string(end) +
                  " are not an increasing range within connectivity (" + std::to_string(n_connectivity) + " entries)");
    }
    const std::int64_t n_nodes = end - begin;
    const auto expected = fixed_node_count(type);
    if (expected ? n_nodes != *expected : n_nodes < 1) {
      throw Error(cell + " has " + std::to_string(n_nodes) + " nodes, expected " +
                  (expected ? std::to_string(*expected) : std::string("at least 1")));
    }
    for (std::int64_t k = begin; k < end; ++k) {
      const std::int64_t node = grid.connectivity[static_cast<std::size_t>(k)];
      if (node < 0 || node >= n_points) {
        throw Error(cell + ": node " + std::to_string(k - begin) + " is point " + std::to_string(node) +
                    ", out of range [0, " + std::to_string(n_points) + ")");
      }
    }
  }
  check_arrays(grid.point_data, grid.n_points(), "point");
  check_arrays(grid.cell_data, n_cells, "cell");
}

namespace {

/// One XML writer run (appended raw binary, zlib, 64-bit headers) into a temporary sibling of
/// path, renamed on success; `what` names the call in errors.
template <class Writer, class Data>
void write_xml(const std::filesystem::path& path, Data* data, const char* what) {
  write_via_temporary(path, [&](const std::filesystem::path& tmp) {
    vtkNew<VtkErrorCollector> errors;
    vtkNew<VtkErrorCollector> pipeline_errors;  // "algorithm returned failure": not the reason
    vtkNew<Writer> writer;
    writer->AddObserver(vtkCommand::ErrorEvent, errors);
    writer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, pipeline_errors);
    writer->SetInputData(data);
    writer->SetFileName(tmp.c_str());
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToZLib();
    writer->SetHeaderTypeToUInt64();
    const int ok = writer->Write();
    if (ok != 1 || writer->GetErrorCode() != vtkErrorCode::NoError || !errors->message().empty() ||
        !pipeline_errors->message().empty()) {
      throw Error(std::string(what) + " " + vtk_quoted(path) + ": " +
                  vtk_failure(writer->GetErrorCode(), *errors, *pipeline_errors));
    }
  });
}

}  // namespace

void write_vtu(const std::filesystem::path& path, const VtkGrid& grid) {
  try {
    check_vtk_grid(grid);
  } catch (const Error& e) {
    throw Error("write_vtu " + vtk_quoted(path) + ": invalid grid: " + e.what());
  }
  const vtkNew<vtkUnstructuredGrid> vtk_grid = to_vtk(grid);
  write_xml<vtkXMLUnstructuredGridWriter>(path, vtk_grid.Get(), "write_vtu");
}

void write_vtp(const std::filesystem::path& path, const VtkGrid& cloud) {
  try {
    if (cloud.n_cells() != 0) throw Error("a point cloud has no cells");
    check_vtk_grid(cloud);
  } catch (const Error& e) {
    throw Error("write_vtp " + vtk_quoted(path) + ": invalid point cloud: " + e.what());
  }
  const auto n = static_cast<vtkIdType>(cloud.n_points());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i) points->SetPoint(i, cloud.points[static_cast<std::size_t>(i)].data());
  vtkNew<vtkTypeInt64Array> offsets, connectivity;
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(n);
  for (vtkIdType i = 0; i <= n; ++i) offsets->SetValue(i, i);
  for (vtkIdType i = 0; i < n; ++i) connectivity->SetValue(i, i);
  vtkNew<vtkCellArray> vertices;
  vertices->SetData(offsets.Get(), connectivity.Get());
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetVerts(vertices);
  for (const auto& a : cloud.point_data) data->GetPointData()->AddArray(to_vtk(a));
  write_xml<vtkXMLPolyDataWriter>(path, data.Get(), "write_vtp");
}

VtkGrid read_vtu(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw Error("read_vtu " + vtk_quoted(path) + ": no such file");
  }
  vtkNew<VtkErrorCollector> errors;
  vtkNew<VtkErrorCollector> pipeline_errors;
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, pipeline_errors);
  if (reader->CanReadFile(path.c_str()) != 1) {
    throw Error("read_vtu " + vtk_quoted(path) + ": not a VTK XML unstructured grid file");
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  if (reader->GetErrorCode() != vtkErrorCode::NoError || !errors->message().empty() ||
      !pipeline_errors->message().empty()) {
    throw Error("read_vtu " + vtk_quoted(path) + ": " + vtk_failure(reader->GetErrorCode(), *errors, *pipeline_errors));
  }
  vtkUnstructuredGrid* in = reader->GetOutput();
  VtkGrid grid;
  const vtkIdType n_points = in->GetNumberOfPoints();
  const vtkIdType n_cells = in->GetNumberOfCells();
  grid.points.resize(static_cast<std::size_t>(n_points));
  for (vtkIdType i = 0; i < n_points; ++i) in->GetPoint(i, grid.points[i].data());
  grid.offsets.reserve(static_cast<std::size_t>(n_cells + 1));
  grid.offsets.push_back(0);
  vtkNew<vtkIdList> nodes;
  for (vtkIdType c = 0; c < n_cells; ++c) {
    grid.cell_types.push_back(in->GetCellType(c));
    in->GetCellPoints(c, nodes);
    for (vtkIdType k = 0; k < nodes->GetNumberOfIds(); ++k) {
      grid.connectivity.push_back(nodes->GetId(k));
    }
    grid.offsets.push_back(static_cast<std::int64_t>(grid.connectivity.size()));
  }
  grid.point_data = from_vtk(in->GetPointData(), n_points);
  grid.cell_data = from_vtk(in->GetCellData(), n_cells);
  return grid;
}

PvdSeries::PvdSeries(std::filesystem::path pvd_path) : pvd_path_(std::move(pvd_path)) {
  if (pvd_path_.filename().empty()) {
    throw Error("PvdSeries: " + vtk_quoted(pvd_path_) + " does not name a file");
  }
  pvd_dir_ = std::filesystem::absolute(pvd_path_).lexically_normal().parent_path();
}

void PvdSeries::add(double time, const std::filesystem::path& vtu_file) {
  if (!std::isfinite(time)) {
    throw Error("PvdSeries " + vtk_quoted(pvd_path_) + ": time of " + vtk_quoted(vtu_file) + " is not finite");
  }
  const std::filesystem::path absolute = std::filesystem::absolute(vtu_file).lexically_normal();
  std::filesystem::path relative = absolute.lexically_relative(pvd_dir_);
  if (relative.empty()) relative = absolute;
  entries_.push_back({time, relative.generic_string()});
}

void PvdSeries::write() const {
  std::ostringstream text;
  text << "<?xml version=\"1.0\"?>\n"
       << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
       << "  <Collection>\n";
  for (const auto& e : entries_) {
    text << "    <DataSet timestep=\"" << format_number(e.time) << "\" group=\"\" part=\"0\" file=\""
         << xml_escape(e.file) << "\"/>\n";
  }
  text << "  </Collection>\n</VTKFile>\n";
  const std::string contents = text.str();
  write_file_atomically(pvd_path_, [&](std::ostream& out) { out << contents; });
}

}  // namespace xefg
