#include "tools/pipeline/nesting_guard.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <fstream>
#include <limits>

#include "engine/content/content_error.h"

namespace pipeline {
namespace {

// XML states.
enum : int {
  kText,
  kTagStart,    // after '<'
  kOpenTag,     // inside <name ...>
  kAttrDouble,  // inside an attribute value in "..."
  kAttrSingle,  // inside an attribute value in '...'
  kCloseTag,    // inside </name>
  kInstruction,
  kBang,         // after "<!"
  kCommentDash,  // after "<!-"
  kComment,
  kCdata,
  kDeclaration,
};

// Braces and JSON states.
enum : int { kCode, kString, kLineComment };

std::string Lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string Extension(const std::string& file) {
  const size_t slash = file.find_last_of("/\\");
  const size_t dot = file.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return Lower(file.substr(dot));
}

uint32_t ReadU32(const uint8_t* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

constexpr uint64_t kToEnd = std::numeric_limits<uint64_t>::max();

// Where the text to scan lies: the syntax and the byte range, from the extension and the first
// bytes of the file (`head`, up to 32 of them). False when the file is not checked.
struct Span {
  NestingSyntax syntax;
  uint64_t begin = 0;
  uint64_t length;
  const char* what;
};

bool SpanOf(const std::string& extension, const uint8_t* head, size_t headSize, Span* span) {
  const bool glbMagic = headSize >= 4 && std::memcmp(head, "glTF", 4) == 0;
  if (extension == ".glb" || (extension == ".gltf" && glbMagic)) {
    // Header (magic, version, length), then the first chunk: length, type 'JSON', the text.
    if (!glbMagic || headSize < 20 || std::memcmp(head + 16, "JSON", 4) != 0) return false;
    *span = {NestingSyntax::kJson, 20, ReadU32(head + 12), "the JSON chunk"};
    return true;
  }
  if (extension == ".gltf") {
    *span = {NestingSyntax::kJson, 0, kToEnd, "the JSON"};
    return true;
  }
  if (extension == ".dae") {
    *span = {NestingSyntax::kXml, 0, kToEnd, "the XML"};
    return true;
  }
  if (extension == ".x") {
    // "xof 0303txt 0032": the format sits in bytes 8..11 ("txt ", "bin ", "tzip", "bzip").
    if (headSize < 12 || std::memcmp(head + 8, "txt ", 4) != 0) return false;
    *span = {NestingSyntax::kXBraces, 0, kToEnd, "the text"};
    return true;
  }
  if (extension == ".fbx") {
    static const char kBinary[] = "Kaydara FBX Binary";
    if (headSize >= sizeof kBinary - 1 && std::memcmp(head, kBinary, sizeof kBinary - 1) == 0)
      return false;
    *span = {NestingSyntax::kFbxBraces, 0, kToEnd, "the text"};
    return true;
  }
  return false;
}

void Refuse(const std::string& file, const Span& span, size_t depth, size_t limit) {
  const char* unit = span.syntax == NestingSyntax::kJson  ? "levels of arrays and objects"
                     : span.syntax == NestingSyntax::kXml ? "levels of elements"
                                                          : "levels of braces";
  throw engine::ContentError(file, std::string(span.what) + " nests " + std::to_string(depth) +
                                       " " + unit + " deep, more than the limit of " +
                                       std::to_string(limit) + "; refused before parsing");
}

}  // namespace

void NestingScanner::Json(char c) {
  if (state_ == kString) {
    if (flag_) {
      flag_ = false;
    } else if (c == '\\') {
      flag_ = true;
    } else if (c == '"') {
      state_ = kCode;
    }
    return;
  }
  if (c == '"') {
    state_ = kString;
  } else if (c == '[' || c == '{') {
    Open();
  } else if (c == ']' || c == '}') {
    Close();
  }
}

void NestingScanner::Braces(char c) {
  if (state_ == kString) {
    if (c == '"') state_ = kCode;
    return;
  }
  if (state_ == kLineComment) {
    if (c == '\n' || c == '\r') state_ = kCode;
    return;
  }
  const bool slash = flag_;
  flag_ = false;
  if (c == '"') {
    state_ = kString;
  } else if (c == '{') {
    Open();
  } else if (c == '}') {
    Close();
  } else if (syntax_ == NestingSyntax::kFbxBraces ? c == ';' : (c == '#' || (slash && c == '/'))) {
    state_ = kLineComment;
  } else if (c == '/' && syntax_ == NestingSyntax::kXBraces) {
    flag_ = true;
  }
}

void NestingScanner::Xml(char c) {
  switch (state_) {
    case kText:
      if (c == '<') state_ = kTagStart;
      return;
    case kTagStart:
      if (c == '/') {
        Close();
        state_ = kCloseTag;
      } else if (c == '?') {
        state_ = kInstruction;
        matched_ = 0;
      } else if (c == '!') {
        state_ = kBang;
      } else {
        Open();
        state_ = kOpenTag;
        flag_ = false;
      }
      return;
    case kOpenTag:
      if (c == '"') {
        state_ = kAttrDouble;
      } else if (c == '\'') {
        state_ = kAttrSingle;
      } else if (c == '>') {
        if (flag_) Close();  // <name ... /> holds nothing
        state_ = kText;
      } else if (!std::isspace(static_cast<unsigned char>(c))) {
        flag_ = c == '/';
      }
      return;
    case kAttrDouble:
      if (c == '"') state_ = kOpenTag;
      return;
    case kAttrSingle:
      if (c == '\'') state_ = kOpenTag;
      return;
    case kCloseTag:
      if (c == '>') state_ = kText;
      return;
    case kInstruction:  // until "?>"
      if (c == '>' && matched_ == 1) state_ = kText;
      matched_ = c == '?' ? 1 : 0;
      return;
    case kBang:
      if (c == '-') {
        state_ = kCommentDash;
      } else if (c == '[') {
        state_ = kCdata;  // "<![CDATA[" until "]]>"
        matched_ = 0;
      } else {
        state_ = kDeclaration;
        matched_ = 0;  // '[' depth of an internal DTD subset
        if (c == '>') state_ = kText;
      }
      return;
    case kCommentDash:
      state_ = c == '-' ? kComment : kDeclaration;
      matched_ = 0;
      return;
    case kComment:  // until "-->"
      if (c == '>' && matched_ >= 2) {
        state_ = kText;
      } else {
        matched_ = c == '-' ? std::min(matched_ + 1, 2) : 0;
      }
      return;
    case kCdata:  // until "]]>"
      if (c == '>' && matched_ >= 2) {
        state_ = kText;
      } else {
        matched_ = c == ']' ? std::min(matched_ + 1, 2) : 0;
      }
      return;
    case kDeclaration:
      if (c == '[') {
        ++matched_;
      } else if (c == ']' && matched_ > 0) {
        --matched_;
      } else if (c == '>' && matched_ == 0) {
        state_ = kText;
      }
      return;
    default:
      return;
  }
}

// NUL bytes are skipped: markup in UTF-16 is then read like its ASCII characters.
void NestingScanner::Feed(const uint8_t* bytes, size_t size) {
  const char* text = reinterpret_cast<const char*>(bytes);
  switch (syntax_) {
    case NestingSyntax::kJson:
      for (size_t i = 0; i < size; ++i)
        if (text[i] != 0) Json(text[i]);
      return;
    case NestingSyntax::kXml:
      for (size_t i = 0; i < size; ++i)
        if (text[i] != 0) Xml(text[i]);
      return;
    case NestingSyntax::kXBraces:
    case NestingSyntax::kFbxBraces:
      for (size_t i = 0; i < size; ++i)
        if (text[i] != 0) Braces(text[i]);
      return;
  }
}

size_t MeasureNestingDepth(const uint8_t* bytes, size_t size, NestingSyntax syntax) {
  NestingScanner scanner(syntax);
  scanner.Feed(bytes, size);
  return scanner.Deepest();
}

bool MeasureSourceNesting(const uint8_t* bytes, size_t size, const std::string& file, size_t* depth,
                          const char* extension) {
  Span span{};
  if (!SpanOf(extension ? std::string(extension) : Extension(file), bytes,
              std::min<size_t>(size, 32), &span) ||
      span.begin >= size)
    return false;
  const size_t length = size_t(std::min<uint64_t>(span.length, size - span.begin));
  *depth = MeasureNestingDepth(bytes + span.begin, length, span.syntax);
  return true;
}

void CheckSourceNesting(const uint8_t* bytes, size_t size, const std::string& file, size_t limit,
                        const char* extension) {
  Span span{};
  size_t depth = 0;
  if (MeasureSourceNesting(bytes, size, file, &depth, extension) && depth > limit) {
    SpanOf(extension ? std::string(extension) : Extension(file), bytes, std::min<size_t>(size, 32),
           &span);
    Refuse(file, span, depth, limit);
  }
}

void CheckSourceFileNesting(const std::string& path, size_t limit) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return;
  uint8_t head[32];
  in.read(reinterpret_cast<char*>(head), sizeof head);
  Span span{};
  if (!SpanOf(Extension(path), head, size_t(in.gcount()), &span)) return;
  in.clear();
  in.seekg(std::streamoff(span.begin));
  NestingScanner scanner(span.syntax);
  uint8_t chunk[1 << 16];
  uint64_t left = span.length;
  while (left > 0 && in) {
    in.read(reinterpret_cast<char*>(chunk),
            std::streamsize(std::min<uint64_t>(left, sizeof chunk)));
    const size_t got = size_t(in.gcount());
    if (got == 0) break;
    scanner.Feed(chunk, got);
    left -= got;
  }
  if (scanner.Deepest() > limit) Refuse(path, span, scanner.Deepest(), limit);
}

}  // namespace pipeline
