#pragma once
/// \file
/// Measurements shared by the impact scenes: fragment identification
/// (friends-of-friends), mass/momentum/kinetic-energy sums and mass-weighted
/// velocity statistics over particle sets.

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <span>
#include <vector>

#include "hvi/core/error.hpp"
#include "hvi/neighbour/kdtree.hpp"

namespace hvi::measure {

/// Fragments of a particle set: `label[i]` is the fragment of particle i
/// (0 = the most massive fragment, then by decreasing mass), `mass[f]` the
/// mass of fragment f.
struct fragments {
  std::vector<std::uint32_t> label;  ///< fragment index per particle
  std::vector<real> mass;            ///< mass per fragment, decreasing
  /// Number of fragments.
  std::size_t count() const noexcept { return mass.size(); }
};

namespace detail {
// Friends-of-friends over the links of `query(tree, nb)` (one-sided lists
// are enough: the union-find joins a pair found from either side).
template <int D, class Query>
fragments fragments_from(std::span<const vec<D>> x, std::span<const real> m, const Query& query) {
  if (x.size() != m.size())
    throw parameter_error("fragments.m", "parameter fragments.m has " + std::to_string(m.size()) +
                                             " entries for " + std::to_string(x.size()) + " positions");
  const std::size_t n = x.size();
  std::vector<std::uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  neighbour::kdtree_search<D> tree;
  tree.build(x);
  neighbour::csr_list nb;
  query(tree, nb);
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t j : nb[i]) {
      const auto a = find(static_cast<std::uint32_t>(i)), b = find(j);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);  // root = lowest index
    }
  // Masses per root, then order roots by decreasing mass (ties: lowest index).
  std::vector<real> root_mass(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) root_mass[find(static_cast<std::uint32_t>(i))] += m[i];
  std::vector<std::uint32_t> roots;
  for (std::size_t i = 0; i < n; ++i)
    if (parent[i] == i) roots.push_back(static_cast<std::uint32_t>(i));
  std::stable_sort(roots.begin(), roots.end(), [&](auto a, auto b) { return root_mass[a] > root_mass[b]; });
  std::vector<std::uint32_t> rank(n, 0);
  fragments f;
  for (std::size_t k = 0; k < roots.size(); ++k) {
    rank[roots[k]] = static_cast<std::uint32_t>(k);
    f.mass.push_back(root_mass[roots[k]]);
  }
  f.label.resize(n);
  for (std::size_t i = 0; i < n; ++i) f.label[i] = rank[find(static_cast<std::uint32_t>(i))];
  return f;
}
}  // namespace detail

/// Friends-of-friends fragment identification: particles closer than
/// `linking_length` (inclusive) belong to the same fragment, transitively.
/// A linking length of about 1.5 particle spacings joins a lattice and
/// separates pieces with a gap of one spacing or more. Ties in mass are
/// ordered by the lowest particle index, so labels are deterministic.
template <int D>
fragments find_fragments(std::span<const vec<D>> x, std::span<const real> m, real linking_length) {
  require_positive("fragments", "linking_length", linking_length);
  return detail::fragments_from(x, m, [&](neighbour::kdtree_search<D>& tree, neighbour::csr_list& nb) {
    tree.query(x, linking_length, nb);
  });
}

/// Friends-of-friends with a linking length per particle: i and j belong to
/// the same fragment when |x_i - x_j| <= max(l_i, l_j), transitively. For a
/// lattice whose spacing varies (scene::fill_plate_graded), with l_i about
/// 1.5 of particle i's own spacing; with all l_i equal it is the overload
/// above exactly.
template <int D>
fragments find_fragments(std::span<const vec<D>> x, std::span<const real> m, std::span<const real> linking_lengths) {
  if (linking_lengths.size() != x.size())
    throw parameter_error("fragments.linking_lengths", "parameter fragments.linking_lengths has " +
                                                            std::to_string(linking_lengths.size()) + " entries for " +
                                                            std::to_string(x.size()) + " positions");
  for (real l : linking_lengths) require_positive("fragments", "linking_length", l);
  return detail::fragments_from(x, m, [&](neighbour::kdtree_search<D>& tree, neighbour::csr_list& nb) {
    tree.query(x, linking_lengths, nb);
  });
}

/// Mass-weighted percentile q in [0, 1] of values `v` with weights `m`: the
/// smallest value below which at least a fraction q of the mass lies.
inline real weighted_percentile(std::span<const real> v, std::span<const real> m, real q) {
  require_in("percentile", "q", q, 0.0, 1.0);
  if (v.empty()) return NAN;
  std::vector<std::size_t> idx(v.size());
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  std::sort(idx.begin(), idx.end(), [&](auto a, auto b) { return v[a] < v[b]; });
  const real total = std::accumulate(m.begin(), m.end(), 0.0);
  real acc = 0;
  for (std::size_t k : idx) {
    acc += m[k];
    if (acc >= q * total) return v[k];
  }
  return v[idx.back()];
}

}  // namespace hvi::measure
