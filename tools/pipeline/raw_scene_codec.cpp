#include "tools/pipeline/raw_scene_codec.h"

#include <cstring>
#include <type_traits>

#include "engine/content/content_error.h"

namespace pipeline {
namespace {

// One list of fields per type serves both directions; the archive decides whether it writes or
// reads each field.
template <class A>
void Fields(A& a, RawNode& n) {
  a(n.name), a(n.parent), a(n.children), a(n.local), a(n.mesh), a(n.skin);
}
template <class A>
void Fields(A& a, RawPrimitive& p) {
  a(p.positions), a(p.normals), a(p.uv0), a(p.jointSets), a(p.weightSets), a(p.indices);
  a(p.material), a(p.hasMorphTargets);
}
template <class A>
void Fields(A& a, RawMesh& m) {
  a(m.name), a(m.primitives);
}
template <class A>
void Fields(A& a, RawSkin& s) {
  a(s.name), a(s.joints), a(s.inverseBind);
}
template <class A>
void Fields(A& a, RawChannel& c) {
  a(c.node), a(c.target), a(c.interpolation), a(c.times), a(c.values);
}
template <class A>
void Fields(A& a, RawClip& c) {
  a(c.name), a(c.channels);
}
template <class A>
void Fields(A& a, RawImage& i) {
  a(i.name), a(i.width), a(i.height), a(i.rgba), a(i.encoded), a(i.isPlaceholder);
}
template <class A>
void Fields(A& a, RawMaterial& m) {
  a(m.name), a(m.baseColor), a(m.baseColorImage), a(m.uvScale), a(m.metallic), a(m.roughness);
  a(m.hasSpecular), a(m.specularColor), a(m.specularFactor);
}
template <class A>
void Fields(A& a, RawScene& s) {
  a(s.sourcePath), a(s.nodes), a(s.roots), a(s.meshes), a(s.skins), a(s.clips), a(s.materials);
  a(s.images), a(s.warnings);
}

class Writer {
 public:
  template <class T>
  void operator()(T& v) {
    if constexpr (std::is_trivially_copyable_v<T>) {
      Raw(&v, sizeof v);
    } else {
      Fields(*this, v);
    }
  }
  void operator()(std::string& s) {
    Count(s.size());
    Raw(s.data(), s.size());
  }
  template <class T>
  void operator()(std::vector<T>& v) {
    Count(v.size());
    if constexpr (std::is_trivially_copyable_v<T>) {
      Raw(v.data(), v.size() * sizeof(T));
    } else {
      for (T& element : v) (*this)(element);
    }
  }
  std::vector<uint8_t> Take() { return std::move(bytes_); }

 private:
  void Count(uint64_t n) { Raw(&n, sizeof n); }
  void Raw(const void* data, size_t size) {
    const uint8_t* p = static_cast<const uint8_t*>(data);
    bytes_.insert(bytes_.end(), p, p + size);
  }
  std::vector<uint8_t> bytes_;
};

class Reader {
 public:
  Reader(const uint8_t* bytes, size_t size, const std::string& file)
      : at_(bytes), left_(size), file_(file) {}

  template <class T>
  void operator()(T& v) {
    if constexpr (std::is_trivially_copyable_v<T>) {
      Raw(&v, sizeof v);
    } else {
      Fields(*this, v);
    }
  }
  void operator()(bool& b) {
    uint8_t v = 0;
    Raw(&v, 1);
    b = v != 0;
  }
  void operator()(std::string& s) {
    s.resize(Count(1));
    Raw(s.data(), s.size());
  }
  template <class T>
  void operator()(std::vector<T>& v) {
    if constexpr (std::is_trivially_copyable_v<T>) {
      v.resize(Count(sizeof(T)));
      Raw(v.data(), v.size() * sizeof(T));
    } else {
      v.resize(Count(1));  // every element takes at least one byte
      for (T& element : v) (*this)(element);
    }
  }
  size_t Left() const { return left_; }

 private:
  size_t Count(size_t elementSize) {
    uint64_t n = 0;
    Raw(&n, sizeof n);
    if (n > left_ / elementSize) Damaged();
    return size_t(n);
  }
  void Raw(void* out, size_t size) {
    if (size > left_) Damaged();
    if (size > 0) std::memcpy(out, at_, size);
    at_ += size;
    left_ -= size;
  }
  [[noreturn]] void Damaged() const {
    throw engine::ContentError(file_, "the importer's child process sent back a damaged scene");
  }

  const uint8_t* at_;
  size_t left_;
  const std::string& file_;
};

}  // namespace

std::vector<uint8_t> EncodeRawScene(const RawScene& scene) {
  Writer writer;
  // The writer only reads; the field lists take non-const references to serve the reader too.
  writer(const_cast<RawScene&>(scene));
  return writer.Take();
}

RawScene DecodeRawScene(const uint8_t* bytes, size_t size, const std::string& file) {
  RawScene scene;
  Reader reader(bytes, size, file);
  reader(scene);
  if (reader.Left() != 0)
    throw engine::ContentError(file, "the importer's child process sent back a damaged scene");
  return scene;
}

}  // namespace pipeline
