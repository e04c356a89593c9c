#include "dsc/mesh/FaceMatching.h"

#include <algorithm>
#include <utility>

namespace dsc {

namespace {

struct FaceUse {
  std::array<Index, 3> key;  // sorted vertices
  Index tet;
  int face;
};

std::array<Index, 3> sortedFace(const std::array<Index, 4>& t, int i) {
  Index a = t[kFaceVertex[i][0]], b = t[kFaceVertex[i][1]], c = t[kFaceVertex[i][2]];
  if (a > b) std::swap(a, b);
  if (b > c) std::swap(b, c);
  if (a > b) std::swap(a, b);
  return {a, b, c};
}

}  // namespace

bool matchFaces(const std::vector<std::array<Index, 4>>& tets, std::size_t vertexCount,
                const std::vector<std::uint8_t>* alive, std::vector<std::array<Index, 4>>& across) {
  const auto live = [&](std::size_t t) { return !alive || (*alive)[t]; };
  across.assign(tets.size(), {kNoIndex, kNoIndex, kNoIndex, kNoIndex});
  std::vector<std::uint32_t> start(vertexCount + 1, 0);
  for (std::size_t t = 0; t < tets.size(); ++t)
    if (live(t))
      for (int i = 0; i < 4; ++i) ++start[static_cast<std::size_t>(sortedFace(tets[t], i)[0]) + 1];
  for (std::size_t v = 0; v < vertexCount; ++v) start[v + 1] += start[v];
  std::vector<std::uint32_t> faces(start[vertexCount]);  // tet * 4 + face
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t t = 0; t < tets.size(); ++t)
      if (live(t))
        for (int i = 0; i < 4; ++i)
          faces[fill[static_cast<std::size_t>(sortedFace(tets[t], i)[0])]++] =
              static_cast<std::uint32_t>(t) * 4u + static_cast<std::uint32_t>(i);
  }
  std::vector<FaceUse> bucket;
  for (std::size_t v = 0; v < vertexCount; ++v) {
    bucket.clear();
    for (std::uint32_t k = start[v]; k < start[v + 1]; ++k) {
      const auto t = static_cast<Index>(faces[k] / 4u);
      const int i = static_cast<int>(faces[k] % 4u);
      bucket.push_back({sortedFace(tets[static_cast<std::size_t>(t)], i), t, i});
    }
    std::sort(bucket.begin(), bucket.end(), [](const FaceUse& x, const FaceUse& y) {
      return x.key < y.key || (x.key == y.key && x.tet < y.tet);
    });
    for (std::size_t k = 0; k < bucket.size();) {
      std::size_t e = k + 1;
      while (e < bucket.size() && bucket[e].key == bucket[k].key) ++e;
      if (e - k > 2) return false;
      if (e - k == 2) {
        across[static_cast<std::size_t>(bucket[k].tet)][static_cast<std::size_t>(bucket[k].face)] = bucket[k + 1].tet;
        across[static_cast<std::size_t>(bucket[k + 1].tet)][static_cast<std::size_t>(bucket[k + 1].face)] = bucket[k].tet;
      }
      k = e;
    }
  }
  return true;
}

}  // namespace dsc
