#pragma once
// GameServices: XNA's service registry. A game registers shared objects (the content manager, the
// graphics device, the input state) by type, and components find them without global state.
//
// Layout: a small vector of (type, pointer) pairs; services are looked up once, at initialisation,
// never per frame. The registry does not own what it holds.

#include <stdexcept>
#include <string>
#include <typeindex>
#include <utility>
#include <vector>

namespace engine {

class GameServices {
 public:
  template <typename T>
  void Add(T* service) {
    for (auto& entry : entries_) {
      if (entry.first == std::type_index(typeid(T))) {
        entry.second = service;
        return;
      }
    }
    entries_.emplace_back(std::type_index(typeid(T)), service);
  }

  template <typename T>
  T* Find() const {
    for (const auto& entry : entries_) {
      if (entry.first == std::type_index(typeid(T))) return static_cast<T*>(entry.second);
    }
    return nullptr;
  }

  // Like Find(), but a missing service is a programming error worth a clear message.
  template <typename T>
  T& Get() const {
    T* service = Find<T>();
    if (!service)
      throw std::logic_error(std::string("service not registered: ") + typeid(T).name());
    return *service;
  }

  template <typename T>
  void Remove() {
    for (auto it = entries_.begin(); it != entries_.end(); ++it) {
      if (it->first == std::type_index(typeid(T))) {
        entries_.erase(it);
        return;
      }
    }
  }

 private:
  std::vector<std::pair<std::type_index, void*>> entries_;
};

}  // namespace engine
