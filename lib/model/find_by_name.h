// The lookup behind the models' Find* functions. Private to lib/model.
#pragma once

#include <string_view>
#include <vector>

namespace tcc::model {

/// The first item named \p name, or nullptr.
template <typename T>
const T* FindByName(const std::vector<T>& items, std::string_view name) {
  for (const T& item : items) {
    if (item.name == name) return &item;
  }
  return nullptr;
}

}  // namespace tcc::model
