#pragma once
// SkeletonReader: the type reader of a model file's skeleton section, the runtime half of a pair
// whose offline half is pipeline::SkeletonWriter (tools/pipeline/skeleton_writer.h). Both name the
// section by content_format::kSkeletonSection and the layout by kSkeletonVersion, as the chapter's
// ContentTypeWriter names the ContentTypeReader that reads what it wrote.
//
// Layout: u32 bone count, then per bone its name, parent (an earlier bone or -1), joint flag,
// local bind TRS and inverse absolute bind matrix (AnimatedModelData).

#include <cstdint>

#include "engine/content/byte_reader.h"
#include "engine/content/content_format.h"
#include "engine/content/model_data.h"

namespace engine {

struct SkeletonReader {
  static constexpr uint32_t kSection = content_format::kSkeletonSection;
  static constexpr uint16_t kVersion = content_format::kSkeletonVersion;
  // Fills the bone arrays of `into` (not its clips).
  static void Read(ByteReader& in, RawAnimatedModel& into);
};

}  // namespace engine
