#pragma once
// Nesting guard: one streaming pass that measures how deeply a source file nests, before the file
// reaches a parser that recurses once per level (tinygltf's JSON conversion, Assimp's Collada, X
// and FBX readers) and would overflow the stack on hostile input.
//
// NestingScanner is a byte-at-a-time state machine fed in chunks of any size: it tracks the
// current and the deepest level, plus the few states that hide brackets (strings, comments, XML
// attribute values, comments, CDATA and declarations). JSON counts [ and {; XML counts open
// elements (self-closing ones return at once); braces count { of text .x (comments // and #) and
// ASCII .fbx (comments ;). NUL bytes are skipped, so UTF-16 markup counts like ASCII. A closing
// bracket with nothing open is ignored: the parser reports it.
//
// CheckSourceNesting() picks the syntax from the extension and the file's header and refuses a
// file deeper than kMaxNestingDepth with a ContentError naming the file, the depth and the limit.
// Binary and compressed .x and binary .fbx are not text and pass unchecked; the Assimp importer
// runs in a child process (isolated_import.h) for what this pass cannot see.

#include <cstddef>
#include <cstdint>
#include <string>

namespace pipeline {

// Far past any real asset (docs/reliability.md lists the depths of the project's corpora) and
// far below the depth at which the parsers overflow an 8 MiB stack, sanitizers included.
constexpr size_t kMaxNestingDepth = 512;

enum class NestingSyntax { kJson, kXml, kXBraces, kFbxBraces };

class NestingScanner {
 public:
  explicit NestingScanner(NestingSyntax syntax) : syntax_(syntax) {}
  void Feed(const uint8_t* bytes, size_t size);
  size_t Deepest() const { return deepest_; }

 private:
  void Open() {
    if (++depth_ > deepest_) deepest_ = depth_;
  }
  void Close() {
    if (depth_ > 0) --depth_;
  }
  void Json(char c);
  void Braces(char c);
  void Xml(char c);

  NestingSyntax syntax_;
  size_t depth_ = 0;
  size_t deepest_ = 0;
  int state_ = 0;      // per-syntax state (strings, comments, tags)
  int matched_ = 0;    // characters matched of a closing sequence ("-->", "]]>", "?>")
  bool flag_ = false;  // JSON: after a backslash; braces: after one '/'; XML: tag ends in '/'
};

// The deepest nesting of `bytes` read as `syntax`.
size_t MeasureNestingDepth(const uint8_t* bytes, size_t size, NestingSyntax syntax);

// The deepest nesting of a whole source file's text, as CheckSourceNesting() measures it; false
// when the guard does not read this kind of file.
bool MeasureSourceNesting(const uint8_t* bytes, size_t size, const std::string& file, size_t* depth,
                          const char* extension = nullptr);

// Refuses `bytes` (the whole file named `file`) when its text nests deeper than `limit`; the
// syntax follows the extension: .gltf, .glb (its JSON chunk), .dae, text .x, ASCII .fbx. Other
// extensions and binary forms pass. `extension` (".gltf", with its dot) overrides the file's own.
void CheckSourceNesting(const uint8_t* bytes, size_t size, const std::string& file,
                        size_t limit = kMaxNestingDepth, const char* extension = nullptr);

// The same check streamed from the file on disk, without reading it whole. A file that cannot be
// opened passes: the importer reports that itself.
void CheckSourceFileNesting(const std::string& path, size_t limit = kMaxNestingDepth);

}  // namespace pipeline
