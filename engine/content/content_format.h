#pragma once
// The compiled content file format: constants shared by the offline writers and the runtime
// readers.
//
// Every value is little-endian. A file is a 16-byte header followed by sections:
//   header:  magic "WKCF" | u16 format version | u16 byte-order mark 0xFEFF
//            | u32 content type tag | u16 content type version | u16 section count
//   section: u32 tag | u16 section version | u16 reserved (0) | u32 payload length
//            | u32 zlib crc32 of the payload | payload bytes
// A model file (content type "MODL") holds one section of each type below; each section has its own
// version, so one type's layout can change without touching the others. Readers skip sections with
// unknown tags (after checking their checksum) and refuse trailing bytes. The limits bound every
// count read from a file so that a hostile count cannot trigger a huge allocation.
//
// The texture section keeps each image as its PNG or JPEG file (the source's own bytes where it had
// one, otherwise PNG-encoded offline), with the size and encoding in front so that both are checked
// before anything is decoded.
//
// The mesh section stores each vertex quantised (vertex_quantization.h) and, where that is smaller,
// compressed with meshoptimizer's codecs; the reader expands them into SkinnedVertex floats.
//
// The animation section stores, per clip, the distinct key time arrays once, then each track with
// the index of its time array, its key encoding and its values: quantised, the track's ranges
// (floats) then its 16-bit words (key_quantisation.h); as floats, 4 per rotation value and 3 per
// translation or scale value (read back with w = 0). The chapter's keyframe list is not stored: the
// reader derives it from the tracks (keyframe_list.h). Fixed-size records match the in-memory
// structs on little-endian hosts, so readers copy them in bulk and then validate every field.

#include <cstddef>
#include <cstdint>

namespace engine::content_format {

constexpr uint32_t FourCC(char a, char b, char c, char d) {
  return uint32_t(uint8_t(a)) | uint32_t(uint8_t(b)) << 8 | uint32_t(uint8_t(c)) << 16 |
         uint32_t(uint8_t(d)) << 24;
}

constexpr uint32_t kMagic = FourCC('W', 'K', 'C', 'F');
// 2: textures hold their PNG/JPEG file; 3: quantised mesh and clip keys
constexpr uint16_t kFormatVersion = 3;
constexpr uint16_t kByteOrderMark = 0xFEFF;  // reads back as 0xFFFE if the byte order is wrong
constexpr size_t kHeaderSize = 16;
constexpr size_t kSectionHeaderSize = 16;
constexpr uint16_t kMaxSections = 64;

// Content types (the whole file) and their versions.
constexpr uint32_t kModelType = FourCC('M', 'O', 'D', 'L');
constexpr uint16_t kModelTypeVersion = 1;

// Section tags and versions, one per type writer/reader pair.
constexpr uint32_t kMeshSection = FourCC('M', 'E', 'S', 'H');  // vertices, indices, parts, meshes
constexpr uint16_t kMeshVersion = 2;  // 2: quantised vertices (vertex_quantization.h)
// How the mesh section (v2) stores its vertex records and its indices.
constexpr uint8_t kRawVertices = 0;
constexpr uint8_t kMeshoptVertices = 1;  // meshoptimizer's vertex codec over the raw records
constexpr uint8_t kIndices16 = 0;
constexpr uint8_t kIndices32 = 1;
constexpr uint8_t kMeshoptIndices = 2;  // meshoptimizer's index codec (triangle lists)
constexpr uint32_t kMaterialSection = FourCC('M', 'A', 'T', 'L');
constexpr uint16_t kMaterialVersion = 1;
constexpr uint32_t kTextureSection = FourCC('T', 'E', 'X', 'R');
constexpr uint16_t kTextureVersion = 2;
// How a texture's image is stored in the texture section (v2), decoded to RGBA8 at load.
constexpr uint32_t kPngEncoding = FourCC('P', 'N', 'G', ' ');
constexpr uint32_t kJpegEncoding = FourCC('J', 'P', 'E', 'G');
constexpr uint32_t kSkeletonSection = FourCC('S', 'K', 'E', 'L');  // AnimatedModelData bones
constexpr uint16_t kSkeletonVersion = 1;
constexpr uint32_t kAnimationSection = FourCC('A', 'N', 'I', 'M');  // AnimationData clips
constexpr uint16_t kAnimationVersion = 3;  // 2: no keyframe records; 3: quantised tracks
// Optional: where the content came from (the importer's name). Older files lack it; old readers
// skip it as an unknown tag.
constexpr uint32_t kSourceSection = FourCC('S', 'R', 'C', 'E');
constexpr uint16_t kSourceVersion = 1;

// Sane limits; a file over any of them is refused before anything is allocated.
constexpr uint64_t kMaxFileSize = uint64_t(1) << 31;
constexpr uint32_t kMaxStringLength = 4096;
constexpr uint32_t kMaxVertices = 1u << 24;
constexpr uint32_t kMaxIndices = 1u << 26;
constexpr uint32_t kMaxParts = 1u << 16;
constexpr uint32_t kMaxMeshes = 1u << 16;
constexpr uint32_t kMaxMaterials = 1u << 12;
constexpr uint32_t kMaxTextures = 1u << 10;
constexpr uint32_t kMaxTextureSize = 16384;
constexpr uint64_t kMaxTexturePixels = uint64_t(1) << 26;  // 8192 x 8192: 256 MiB decoded
constexpr uint32_t kMaxClips = 1u << 12;
constexpr uint32_t kMaxTracksPerClip = 1u << 16;
constexpr uint32_t kMaxKeysPerTrack = 1u << 22;
constexpr uint32_t kMaxKeyframesPerClip = 1u << 24;

// Fixed record sizes in bytes, as written.
constexpr size_t kPartRecordSize = 24;  // 5 u32 and the count of extra index sets

}  // namespace engine::content_format
