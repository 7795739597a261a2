#include "framework/assembly/assembler.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <numeric>
#include <span>
#include <thread>
#include <type_traits>

#include "framework/assembly/block_accumulator.hpp"
#include "framework/core/error.hpp"

namespace xefg {

template <int dim>
Assembler<dim>::Assembler(const Approximation<dim>& approximation, const DofMap& dofs, int n_threads)
    : approximation_(approximation), dofs_(dofs), n_threads_(std::max(1, n_threads)) {
  if (dofs.n_basis() != approximation.n_basis())
    throw Error("Assembler: dof map has " + std::to_string(dofs.n_basis()) + " basis functions, approximation " +
                std::to_string(approximation.n_basis()));
}

template <int dim>
void Assembler<dim>::build_pattern(const std::vector<const QuadratureScheme<dim>*>& schemes) {
  const auto n = static_cast<std::size_t>(approximation_.n_basis());
  // One pass over the cells' supports (each search done once, kept in CSR per scheme and
  // cell), then the incidence basis → cells (CSR), then each row as the union of its cells'
  // supports, gathered with a stamp per column (O(Σ_cells |support|²) stamps, no sort of the
  // duplicates) and sorted once. Memory is Σ_cells |support|, not its square.
  std::vector<std::vector<Index>> support_offsets(schemes.size()), support_ids(schemes.size());
  std::vector<Index> count(n + 1, 0);
  std::vector<Index> ids;
  for (std::size_t si = 0; si < schemes.size(); ++si) {
    const auto* s = schemes[si];
    auto& offsets = support_offsets[si];
    auto& all_ids = support_ids[si];
    offsets.assign(1, 0);
    for (Index c = 0; c < s->n_cells(); ++c) {
      s->cell_support(c, approximation_, ids);
      for (const Index i : ids) ++count[static_cast<std::size_t>(i) + 1];
      all_ids.insert(all_ids.end(), ids.begin(), ids.end());
      offsets.push_back(static_cast<Index>(all_ids.size()));
    }
  }
  // incident[start[i] .. start[i+1]): the (scheme, cell) pairs whose support holds basis i, as
  // spans into support_ids.
  std::vector<std::size_t> start(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) start[i + 1] = start[i] + static_cast<std::size_t>(count[i + 1]);
  std::vector<std::span<const Index>> incident(start[n]);
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  schedules_.clear();
  for (std::size_t si = 0; si < schemes.size(); ++si) {
    const auto& off = support_offsets[si];
    for (Index c = 0; c < schemes[si]->n_cells(); ++c) {
      const std::span<const Index> cell_ids(
          support_ids[si].data() + off[static_cast<std::size_t>(c)],
          static_cast<std::size_t>(off[static_cast<std::size_t>(c) + 1] - off[static_cast<std::size_t>(c)]));
      for (const Index i : cell_ids) incident[fill[static_cast<std::size_t>(i)]++] = cell_ids;
    }
    Schedule schedule = make_schedule(off, support_ids[si]);
    if (!schedule.cells.empty()) schedules_[schemes[si]] = std::move(schedule);
  }
  graph_offsets_.assign(n + 1, 0);
  graph_cols_.clear();
  std::vector<Index> stamp(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const auto row_start = static_cast<std::ptrdiff_t>(graph_cols_.size());
    for (std::size_t k = start[i]; k < start[i + 1]; ++k)
      for (const Index j : incident[k])
        if (stamp[static_cast<std::size_t>(j)] != static_cast<Index>(i)) {
          stamp[static_cast<std::size_t>(j)] = static_cast<Index>(i);
          graph_cols_.push_back(j);
        }
    if (start[i] == start[i + 1]) graph_cols_.push_back(static_cast<Index>(i));  // isolated basis: keep the diagonal
    std::sort(graph_cols_.begin() + row_start, graph_cols_.end());
    graph_offsets_[i + 1] = static_cast<Index>(graph_cols_.size());
  }
  // The cells' supports are kept per scheme (add() takes a cell whose ids are these as inside
  // the pattern), and with them the scatter offsets per cell, 16 bits each, within the memory
  // bound (Σ n_c² ≤ 4 nnz(K)).
  offsets_.clear();
  const auto nnz = static_cast<std::size_t>(graph_offsets_.back()) *
                   static_cast<std::size_t>(dofs_.n_components() * dofs_.n_components());
  std::vector<Index> slot;
  Index longest_row = 0;
  for (std::size_t i = 0; i < n; ++i) longest_row = std::max(longest_row, graph_offsets_[i + 1] - graph_offsets_[i]);
  for (std::size_t si = 0; si < schemes.size(); ++si) {
    if (offsets_.contains(schemes[si])) continue;
    std::size_t n_positions = 0;
    for (std::size_t c = 0; c + 1 < support_offsets[si].size(); ++c) {
      const auto nc = static_cast<std::size_t>(support_offsets[si][c + 1] - support_offsets[si][c]);
      n_positions += nc * nc;
    }
    CellOffsets kept;  // the supports move in (not needed after this loop)
    kept.cell_start = std::move(support_offsets[si]);
    kept.ids = std::move(support_ids[si]);
    kept.has_positions = keep_offsets_ && longest_row <= 65535 && n_positions <= 4 * nnz;
    if (kept.has_positions) {
      const auto& off = kept.cell_start;
      kept.positions.resize(n_positions);
      kept.position_start.assign(1, 0);
      for (std::size_t c = 0; c + 1 < off.size(); ++c) {
        const std::span<const Index> cell_ids(kept.ids.data() + off[c], static_cast<std::size_t>(off[c + 1] - off[c]));
        find_offsets(cell_ids, slot,
                     kept.positions.data() + kept.position_start.back());  // in the pattern by construction
        kept.position_start.push_back(kept.position_start.back() + cell_ids.size() * cell_ids.size());
      }
    }
    offsets_[schemes[si]] = std::move(kept);
  }
}

template <int dim>
template <class Offset>
bool Assembler<dim>::find_offsets(std::span<const Index> ids, std::vector<Index>& slot, Offset* out) const {
  // The row's entries are spread into the map (basis id → offset in the row), then read at the
  // cell's ids: no search, no sort; an entry left from an earlier row is caught by the check
  // row[offset] == id (branch-free; the clamp keeps a stale offset inside the row).
  if (slot.size() < static_cast<std::size_t>(dofs_.n_basis()))
    slot.assign(static_cast<std::size_t>(dofs_.n_basis()), 0);
  const auto n = static_cast<std::size_t>(ids.size());
  bool inside = true;
  for (std::size_t b = 0; b < n; ++b) {
    const auto row_b = static_cast<std::size_t>(ids[b]);
    const Index* row = graph_cols_.data() + graph_offsets_[row_b];
    const Index row_len = graph_offsets_[row_b + 1] - graph_offsets_[row_b];
#pragma GCC unroll 4
    for (Index j = 0; j < row_len; ++j) slot[static_cast<std::size_t>(row[j])] = j;
    for (std::size_t a = 0; a < n; ++a) {
      const Index id = ids[a];
      const Index at = slot[static_cast<std::size_t>(id)];
      inside &= (at < row_len) & (row[std::min(at, row_len - 1)] == id);
      out[b * n + a] = static_cast<Offset>(at);
    }
  }
  return inside;
}

namespace {

// Z-order (Morton) key of a point in [lo, lo + extent]: 21 bits per coordinate, interleaved.
template <int dim>
std::uint64_t morton_key(const Vec<dim>& x, const Vec<dim>& lo, const Vec<dim>& inv_extent) {
  constexpr int bits = 21;
  constexpr double top = static_cast<double>((1u << bits) - 1);
  std::uint64_t key = 0;
  for (int k = 0; k < dim; ++k) {
    const auto u = static_cast<std::uint64_t>(std::clamp((x[k] - lo[k]) * inv_extent[k], 0.0, 1.0) * top);
    for (int b = 0; b < bits; ++b) key |= ((u >> b) & 1u) << (b * dim + k);
  }
  return key;
}

}  // namespace

template <int dim>
typename Assembler<dim>::Schedule Assembler<dim>::make_schedule(const std::vector<Index>& offsets,
                                                                const std::vector<Index>& ids) const {
  const std::size_t n_cells = offsets.size() - 1;
  Schedule schedule;
  if (n_cells == 0) return schedule;
  // Cells in Z-order of their supports' centroids, cut into tiles of consecutive cells.
  std::vector<Vec<dim>> centre(n_cells, Vec<dim>::Zero());
  Vec<dim> lo = Vec<dim>::Constant(1e300), hi = Vec<dim>::Constant(-1e300);
  for (std::size_t c = 0; c < n_cells; ++c) {
    const Index b = offsets[c], e = offsets[c + 1];
    for (Index k = b; k < e; ++k) centre[c] += approximation_.basis_node(ids[static_cast<std::size_t>(k)]);
    if (e > b) centre[c] /= static_cast<double>(e - b);
    lo = lo.cwiseMin(centre[c]), hi = hi.cwiseMax(centre[c]);
  }
  const Vec<dim> inv_extent = (hi - lo).cwiseMax(1e-300).cwiseInverse();
  std::vector<std::pair<std::uint64_t, Index>> keyed(n_cells);
  for (std::size_t c = 0; c < n_cells; ++c)
    keyed[c] = {morton_key<dim>(centre[c], lo, inv_extent), static_cast<Index>(c)};
  std::sort(keyed.begin(), keyed.end());
  const std::size_t n_tiles = (n_cells + tile_cells - 1) / tile_cells;
  // Greedy colouring of the tiles: no two tiles of one colour share a basis function.
  std::vector<std::uint64_t> used(static_cast<std::size_t>(approximation_.n_basis()), 0);
  std::vector<int> color(n_tiles);
  for (std::size_t t = 0; t < n_tiles; ++t) {
    std::uint64_t taken = 0;
    const std::size_t b = t * tile_cells, e = std::min(n_cells, b + tile_cells);
    for (std::size_t r = b; r < e; ++r) {
      const auto c = static_cast<std::size_t>(keyed[r].second);
      for (Index k = offsets[c]; k < offsets[c + 1]; ++k)
        taken |= used[static_cast<std::size_t>(ids[static_cast<std::size_t>(k)])];
    }
    if (taken == ~std::uint64_t{0}) return Schedule{};  // > 64 colours: natural order, one thread
    color[t] = std::countr_one(taken);
    for (std::size_t r = b; r < e; ++r) {
      const auto c = static_cast<std::size_t>(keyed[r].second);
      for (Index k = offsets[c]; k < offsets[c + 1]; ++k)
        used[static_cast<std::size_t>(ids[static_cast<std::size_t>(k)])] |= std::uint64_t{1} << color[t];
    }
  }
  // Tiles stored colour after colour (in Z-order within a colour), their cells contiguous.
  const int n_colors = 1 + *std::max_element(color.begin(), color.end());
  std::vector<std::size_t> tile_order(n_tiles);
  std::iota(tile_order.begin(), tile_order.end(), std::size_t{0});
  std::stable_sort(tile_order.begin(), tile_order.end(),
                   [&](std::size_t u, std::size_t v) { return color[u] < color[v]; });
  schedule.z_order.resize(n_cells);
  for (std::size_t r = 0; r < n_cells; ++r) schedule.z_order[r] = keyed[r].second;
  schedule.cells.reserve(n_cells);
  schedule.tile_offsets.assign(1, 0);
  schedule.color_offsets.assign(static_cast<std::size_t>(n_colors) + 1, 0);
  for (const std::size_t t : tile_order) {
    const std::size_t b = t * tile_cells, e = std::min(n_cells, b + tile_cells);
    for (std::size_t r = b; r < e; ++r) schedule.cells.push_back(keyed[r].second);
    schedule.tile_offsets.push_back(static_cast<Index>(schedule.cells.size()));
    ++schedule.color_offsets[static_cast<std::size_t>(color[t]) + 1];
  }
  for (int k = 0; k < n_colors; ++k)
    schedule.color_offsets[static_cast<std::size_t>(k) + 1] += schedule.color_offsets[static_cast<std::size_t>(k)];
  return schedule;
}

template <int dim>
void Assembler<dim>::release_pattern() {
  schedules_.clear();
  offsets_.clear();
  // swap, not clear(): the capacity goes too
  std::vector<Index>().swap(graph_offsets_);
  std::vector<Index>().swap(graph_cols_);
}

template <int dim>
SparseMatrix Assembler<dim>::make_matrix() const {
  if (graph_offsets_.empty()) throw Error("Assembler::make_matrix: build_pattern() was not called");
  const int nc = dofs_.n_components();
  const Index n = dofs_.n_field_dofs();
  SparseMatrix K(n, n);
  const std::size_t nnz = static_cast<std::size_t>(graph_offsets_.back()) * static_cast<std::size_t>(nc * nc);
  K.resizeNonZeros(static_cast<Index>(nnz));
  Index* outer = K.outerIndexPtr();
  Index* inner = K.innerIndexPtr();
  std::fill(K.valuePtr(), K.valuePtr() + nnz, 0.0);
  Index pos = 0;
  for (Index I = 0; I < dofs_.n_basis(); ++I) {
    const Index row_begin = graph_offsets_[static_cast<std::size_t>(I)];
    const Index row_end = graph_offsets_[static_cast<std::size_t>(I) + 1];
    for (int k = 0; k < nc; ++k) {
      // Column dofs_.dof(I, k) holds rows dof(J, l) for J in graph(I), l = 0..nc-1 (sorted).
      outer[dofs_.dof(I, k)] = pos;
      for (Index e = row_begin; e < row_end; ++e)
        for (int l = 0; l < nc; ++l) inner[pos++] = dofs_.dof(graph_cols_[static_cast<std::size_t>(e)], l);
    }
  }
  outer[n] = pos;
  return K;
}

template <int dim>
void Assembler<dim>::add_cells(const QuadratureScheme<dim>& scheme, const Integrand<dim>& integrand, const Index* cells,
                               Index n_cells, const CellOffsets* kept, double* values, double* rhs,
                               const NonlinearInput& nonlinear) const {
  const int nc = dofs_.n_components();
  PointValues<dim> pv;
  pv.request_hessians(integrand.needs_hessians());
  Matrix ke;
  Vector fe;
  Vector u_cell;
  const bool contextual = integrand.uses_cell_context();
  std::vector<Index> position;           // per (a, b) pair: offset of a within graph row b
  thread_local std::vector<Index> slot;  // for find_offsets (n_basis entries, kept per thread)
  thread_local BlockAccumulator block;   // the dense block (its memory kept per thread)
  block.reset(0, nc, 0);                 // empty, and no capacity until a cell needs it
  const BasisGraphView graph{graph_offsets_.data(), graph_cols_.data()};
  for (Index e = 0; e < n_cells; ++e) {
    const Index c = cells ? cells[e] : e;
    scheme.reinit(c, approximation_, pv);
    const int n = pv.n_shapes();
    if (n == 0) continue;
    if (pv.hessians_requested() && !pv.has_hessians())
      throw InputError("the integrand '" + integrand.name() + "' needs second derivatives, which the scheme '" +
                       scheme.name() + "' does not provide (it sets its own shape data); use Gauss integration");
    const auto ids = pv.basis_ids();
    const int nd = n * nc;
    if (contextual) {  // one call for tangent and residual, from the cell's unknowns and state
      if (u_cell.size() < nd) u_cell.resize(nd);
      for (int a = 0; a < n; ++a)
        for (int k = 0; k < nc; ++k)
          u_cell[a * nc + k] = (*nonlinear.u)[dofs_.dof(ids[static_cast<std::size_t>(a)], k)];
      if (values && ke.rows() < nd) ke.resize(nd, nd);
      if (rhs && fe.size() < nd) fe.resize(nd);
      auto kv = ke.topLeftCorner(values ? nd : 0, values ? nd : 0);
      auto fv = fe.head(rhs ? nd : 0);
      kv.setZero();
      fv.setZero();
      std::span<const double> history;
      std::span<double> trial;
      if (nonlinear.state) history = nonlinear.state->committed(c), trial = nonlinear.state->trial(c);
      const CellContext<dim> context{pv,
                                     c,
                                     nc,
                                     std::span<const double>(u_cell.data(), static_cast<std::size_t>(nd)),
                                     history,
                                     trial,
                                     nonlinear.time};
      integrand.add_cell(context, kv, fv);
    }
    if (values) {
      if (ke.rows() < nd) ke.resize(nd, nd);
      auto kv = ke.topLeftCorner(nd, nd);
      if (!contextual) {
        kv.setZero();
        integrand.add_cell_matrix(pv, kv);
      }
      // A cell whose ids are those build_pattern saw is inside the pattern: its offsets in each
      // graph row b are kept from there, or it goes into the dense block. Else they are found now.
      const std::uint16_t* kept_positions = nullptr;
      bool in_pattern = false;
      if (kept) {
        const auto cu = static_cast<std::size_t>(c);
        in_pattern = cu + 1 < kept->cell_start.size() && kept->cell_start[cu + 1] - kept->cell_start[cu] == n &&
                     std::equal(ids.begin(), ids.end(), kept->ids.data() + kept->cell_start[cu]);
        if (in_pattern && kept->has_positions) kept_positions = kept->positions.data() + kept->position_start[cu];
      }
      if (!kept_positions && in_pattern && dense_blocks_ && block.capacity() == 0)
        block.reset(dofs_.n_basis(), nc, std::max(2 * n, dense_block_dofs / nc));
      if (!kept_positions && in_pattern && dense_blocks_ && n <= block.capacity()) {
        block.add(ids, kv.data(), kv.outerStride(), graph, values);
      } else {
        if (!kept_positions) {
          position.resize(static_cast<std::size_t>(n * n));
          if (!find_offsets(ids, slot, position.data()))
            throw Error("Assembler: integration cell couples basis functions outside the pattern (scheme '" +
                        scheme.name() + "' was not passed to build_pattern)");
        }
        if (kept_positions)
          scatter_cell(ids, kv.data(), kv.outerStride(), kept_positions, values);
        else
          scatter_cell(ids, kv.data(), kv.outerStride(), position.data(), values);
      }
    }
    if (rhs) {
      if (fe.size() < nd) fe.resize(nd);
      auto fv = fe.head(nd);
      if (!contextual) {
        fv.setZero();
        integrand.add_cell_vector(pv, fv);
      }
      for (int a = 0; a < n; ++a)
        for (int k = 0; k < nc; ++k) rhs[dofs_.dof(ids[static_cast<std::size_t>(a)], k)] += fv(a * nc + k);
    }
  }
  block.flush(graph, values);
}

template <int dim>
template <class Offset>
void Assembler<dim>::scatter_cell(std::span<const Index> ids, const double* ke, Index ld, const Offset* positions,
                                  double* values) const {
  // Column dof(b, l) starts at graph_offsets_[b]·nc² + l · (row length · nc). The component
  // count is a compile-time constant for 2 and 3 (unrolled inner loops).
  const auto n = static_cast<int>(ids.size());
  auto scatter = [&](auto components) {
    constexpr int NC = decltype(components)::value;
    const int ncv = NC > 0 ? NC : dofs_.n_components();
    for (int b = 0; b < n; ++b) {
      const auto row_b = static_cast<std::size_t>(ids[static_cast<std::size_t>(b)]);
      const Index row_len = graph_offsets_[row_b + 1] - graph_offsets_[row_b];
      const std::size_t base = static_cast<std::size_t>(graph_offsets_[row_b]) * static_cast<std::size_t>(ncv * ncv);
      const Offset* pos = positions + static_cast<std::size_t>(b) * static_cast<std::size_t>(n);
      for (int l = 0; l < ncv; ++l) {
        double* __restrict col = values + base + static_cast<std::size_t>(l) * static_cast<std::size_t>(row_len * ncv);
        const double* __restrict src = ke + static_cast<std::ptrdiff_t>(b * ncv + l) * ld;
        for (int a = 0; a < n; ++a) {
          double* dst = col + static_cast<std::size_t>(pos[a]) * static_cast<std::size_t>(ncv);
          if constexpr (NC == 2) {  // one SIMD add per node block row
            Eigen::Map<Eigen::Array2d>(dst) += Eigen::Map<const Eigen::Array2d>(src + 2 * a);
          } else {
            for (int k = 0; k < ncv; ++k) dst[k] += src[a * ncv + k];
          }
        }
      }
    }
  };
  if (dofs_.n_components() == 2)
    scatter(std::integral_constant<int, 2>{});
  else if (dofs_.n_components() == 3)
    scatter(std::integral_constant<int, 3>{});
  else
    scatter(std::integral_constant<int, 0>{});
}

template <int dim>
void Assembler<dim>::add(const QuadratureScheme<dim>& scheme, const Integrand<dim>& integrand, SparseMatrix* K,
                         Vector* f) const {
  if (integrand.uses_cell_context())
    throw Error("Assembler::add: integrand '" + integrand.name() + "' is nonlinear and needs the current unknowns");
  add_with(scheme, integrand, K, f, NonlinearInput{});
}

template <int dim>
void Assembler<dim>::add(const QuadratureScheme<dim>& scheme, const Integrand<dim>& integrand, SparseMatrix* K,
                         Vector* f, const Vector& u, QuadratureState* state, double time) const {
  if (u.size() != dofs_.n_field_dofs()) throw Error("Assembler::add: unknowns do not match the dof map");
  if (integrand.state_size() > 0 &&
      (!state || state->n_cells() != scheme.n_cells() || state->n_values() != integrand.state_size()))
    throw Error("Assembler::add: integrand '" + integrand.name() + "' needs a QuadratureState of its scheme");
  add_with(scheme, integrand, K, f, NonlinearInput{&u, integrand.state_size() > 0 ? state : nullptr, time});
}

template <int dim>
void Assembler<dim>::add_with(const QuadratureScheme<dim>& scheme, const Integrand<dim>& integrand, SparseMatrix* K,
                              Vector* f, const NonlinearInput& nonlinear) const {
  double* values = nullptr;
  double* rhs = nullptr;
  if (K && integrand.has_matrix()) {
    if (graph_offsets_.empty())
      throw Error("Assembler::add: no pattern (build_pattern() not called, or its pattern released)");
    if (K->nonZeros() != graph_offsets_.back() * dofs_.n_components() * dofs_.n_components())
      throw Error("Assembler::add: matrix does not have this assembler's pattern (use make_matrix())");
    values = K->valuePtr();
  }
  if (f && integrand.has_vector()) {
    if (f->size() < dofs_.n_field_dofs()) throw Error("Assembler::add: right-hand side too short");
    rhs = f->data();
  }
  if (!values && !rhs) return;
  const Index n_cells = scheme.n_cells();
  const auto found_offsets = offsets_.find(&scheme);
  const CellOffsets* kept = found_offsets == offsets_.end() ? nullptr : &found_offsets->second;
  const auto found = schedules_.find(&scheme);
  if (found == schedules_.end()) {
    add_cells(scheme, integrand, nullptr, n_cells, kept, values, rhs, nonlinear);
    return;
  }
  const Schedule& sc = found->second;
  if (n_threads_ == 1 || n_cells < 4000) {  // one thread: plain Z-order, the best locality
    add_cells(scheme, integrand, sc.z_order.data(), static_cast<Index>(sc.z_order.size()), kept, values, rhs,
              nonlinear);
    return;
  }
  // Colour by colour; within a colour no two tiles share a basis function, so the threads
  // write disjoint entries of K and f. Each thread takes a contiguous run of the colour's tiles.
  // The pool's threads persist across colours and add() calls (created with the first one).
  std::call_once(pool_once_, [&] { pool_ = std::make_unique<ThreadPool>(n_threads_); });
  const int n_threads = pool_->size();
  for (std::size_t k = 0; k + 1 < sc.color_offsets.size(); ++k) {
    const Index first_tile = sc.color_offsets[k];
    const Index n_tiles = sc.color_offsets[k + 1] - first_tile;
    pool_->run([&](int t) {
      const Index tb = first_tile + n_tiles * t / n_threads, te = first_tile + n_tiles * (t + 1) / n_threads;
      // Tile by tile, so the dense blocks (and with them the sums) do not depend on the split.
      for (Index tile = tb; tile < te; ++tile) {
        const Index b = sc.tile_offsets[static_cast<std::size_t>(tile)];
        const Index e = sc.tile_offsets[static_cast<std::size_t>(tile) + 1];
        add_cells(scheme, integrand, sc.cells.data() + b, e - b, kept, values, rhs, nonlinear);
      }
    });
  }
}

template class Assembler<2>;
template class Assembler<3>;

}  // namespace xefg
