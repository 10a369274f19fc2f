#include "sim/contact_list.hpp"

namespace soilbin {

void Incidence::build(std::size_t particles, const std::vector<Index>& i, const std::vector<Index>& j) {
  offset.assign(particles + 1, 0);
  for (std::size_t k = 0; k < i.size(); ++k) {
    ++offset[i[k] + 1];
    ++offset[j[k] + 1];
  }
  for (std::size_t p = 0; p < particles; ++p) offset[p + 1] += offset[p];
  entry.resize(offset[particles]);
  std::vector<Index> fill(offset.begin(), offset.end() - 1);
  // Serial fill in interaction order: each row ends up sorted, whatever the thread count.
  for (std::size_t k = 0; k < i.size(); ++k) {
    entry[fill[i[k]]++] = static_cast<Index>(k << 1);
    entry[fill[j[k]]++] = static_cast<Index>((k << 1) | 1u);
  }
}

void Incidence::build_one_sided(std::size_t particles, const std::vector<Index>& owner) {
  offset.assign(particles + 1, 0);
  for (Index p : owner) ++offset[p + 1];
  for (std::size_t p = 0; p < particles; ++p) offset[p + 1] += offset[p];
  entry.resize(offset[particles]);
  std::vector<Index> fill(offset.begin(), offset.end() - 1);
  for (std::size_t k = 0; k < owner.size(); ++k) entry[fill[owner[k]]++] = static_cast<Index>(k << 1);
}

void merge_wall_history(const WallContactList& old, WallContactList& fresh) {
  std::size_t a = 0;
  for (std::size_t b = 0; b < fresh.size(); ++b) {
    const Index fp = fresh.particle[b], fw = fresh.wall[b];
    while (a < old.size() && (old.particle[a] < fp || (old.particle[a] == fp && old.wall[a] < fw))) ++a;
    if (a < old.size() && old.particle[a] == fp && old.wall[a] == fw) fresh.shear[b] = old.shear[a];
  }
}

}  // namespace soilbin
