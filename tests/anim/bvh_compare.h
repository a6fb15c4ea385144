// Exact equality of two BVH motions, for round-trip tests.
#pragma once

#include "anim/bvh.h"

namespace hanim::test {

inline bool sameBvh(const anim::BvhMotion& a, const anim::BvhMotion& b) {
  return a.names == b.names && a.parents == b.parents && a.offsets == b.offsets &&
         a.channelStart == b.channelStart && a.channels == b.channels &&
         a.endSiteParents == b.endSiteParents && a.endSiteOffsets == b.endSiteOffsets &&
         a.frameCount == b.frameCount && a.frameTime == b.frameTime && a.values == b.values;
}

}  // namespace hanim::test
