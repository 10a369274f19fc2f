// Parallel bonds: installation, removal of broken ones, and their place in the pair list
// (the force law itself is in bond_model.hpp, evaluated with the pair's contact). Bonds are
// kept in (i, j) order, like the pairs, so that the pair kernel reads them in sequence.
#include <algorithm>
#include <numeric>

#include "sim/world.hpp"

namespace soilbin {

std::size_t install_bonds(const Model& model, Data& d, double gap_tolerance) {
  const Particles& p = d.particles;
  if (gap_tolerance > model.neighbor_skin) {
    // The list does not reach that far: bond from a wider candidate list, and let the next
    // rebuild attach the new bonds to the ordinary list.
    PairList wide;
    sort_bonds(d);
    build_pair_list(p, gap_tolerance, d.bonds, d.pairs, wide, d.scratch.pair_list);
    d.pairs = std::move(wide);
    d.pair_incidence.build(p.size(), d.pairs.i, d.pairs.j);
    compute_pair_laws(model, d);
    d.lists_stale = true;
  }
  std::size_t added = 0;
  for (std::size_t k = 0; k < d.pairs.size(); ++k) {
    if (d.pairs.bond[k] >= 0) continue;  // already bonded
    const Index i = d.pairs.i[k], j = d.pairs.j[k];
    const double gap = (p.position[j] - p.position[i]).norm() - p.radius[i] - p.radius[j];
    if (gap > gap_tolerance) continue;
    const std::size_t b = d.bonds.size();
    d.bonds.resize(b + 1);
    d.bonds.i[b] = i;  // pairs have i < j, and so do bonds
    d.bonds.j[b] = j;
    d.pairs.bond[k] = static_cast<std::int32_t>(b);
    ++added;
  }
  return added;
}

void drop_broken_bonds(Data& d) {
  BondList& b = d.bonds;
  std::vector<std::size_t> intact;
  for (std::size_t k = 0; k < b.size(); ++k)
    if (b.intact[k]) intact.push_back(k);
  if (intact.size() != b.size()) take_rows(b, intact, "bond");
}

void sort_bonds(Data& d) {
  BondList& b = d.bonds;
  auto less = [&](std::size_t x, std::size_t y) { return b.i[x] != b.i[y] ? b.i[x] < b.i[y] : b.j[x] < b.j[y]; };
  bool sorted = true;
  for (std::size_t k = 1; k < b.size() && sorted; ++k) sorted = less(k - 1, k);
  if (sorted) return;
  std::vector<std::size_t> order(b.size());  // order[new] = old
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), less);
  std::vector<std::int32_t> new_of(b.size());
  for (std::size_t k = 0; k < order.size(); ++k) new_of[order[k]] = static_cast<std::int32_t>(k);
  take_rows(b, order, "bond");
  for (auto& k : d.pairs.bond)
    if (k >= 0) k = new_of[static_cast<std::size_t>(k)];
}

}  // namespace soilbin
