// Parallel bonds: installation, removal of broken ones, and their place in the pair list
// (the force law itself is in bond_model.hpp, evaluated with the pair's contact).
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
    build_pair_candidates(p, gap_tolerance, wide);
    merge_pair_history(d.pairs, wide);
    attach_bonds_to_pairs(d, wide);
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
  std::size_t keep = 0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (!b.intact[k]) continue;
    if (keep != k) {
      b.i[keep] = b.i[k];
      b.j[keep] = b.j[k];
      b.normal_force[keep] = b.normal_force[k];
      b.shear_force[keep] = b.shear_force[k];
      b.twist_moment[keep] = b.twist_moment[k];
      b.bend_moment[keep] = b.bend_moment[k];
      b.intact[keep] = 1;
    }
    ++keep;
  }
  b.resize(keep);
}

void attach_bonds_to_pairs(Data& d, PairList& pairs) {
  const BondList& b = d.bonds;
  std::vector<std::size_t> order(b.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    return b.i[x] != b.i[y] ? b.i[x] < b.i[y] : b.j[x] < b.j[y];
  });
  // Merge the bonded pairs (sorted) into the candidates (sorted): a bond stretched past
  // the candidate distance still needs its pair.
  PairList out;
  out.resize(pairs.size() + b.size());
  std::size_t a = 0, c = 0, o = 0;
  auto less = [&](std::size_t p, std::size_t q) {
    return pairs.i[p] != b.i[q] ? pairs.i[p] < b.i[q] : pairs.j[p] < b.j[q];
  };
  while (a < pairs.size() || c < order.size()) {
    const bool take_pair = c == order.size() || (a < pairs.size() && less(a, order[c]));
    const bool same = a < pairs.size() && c < order.size() && pairs.i[a] == b.i[order[c]] && pairs.j[a] == b.j[order[c]];
    if (same) {
      out.i[o] = pairs.i[a]; out.j[o] = pairs.j[a]; out.shear[o] = pairs.shear[a];
      out.bond[o] = static_cast<std::int32_t>(order[c]);
      ++a; ++c;
    } else if (take_pair) {
      out.i[o] = pairs.i[a]; out.j[o] = pairs.j[a]; out.shear[o] = pairs.shear[a];
      out.bond[o] = -1;
      ++a;
    } else {
      out.i[o] = b.i[order[c]]; out.j[o] = b.j[order[c]];
      out.bond[o] = static_cast<std::int32_t>(order[c]);
      ++c;
    }
    ++o;
  }
  out.resize(o);
  pairs = std::move(out);
}

}  // namespace soilbin
