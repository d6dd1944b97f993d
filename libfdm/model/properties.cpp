#include "libfdm/model/properties.h"

namespace sortie {

std::string PropertyRegistry::canonical(std::string_view name) {
  while (!name.empty() && (name.front() == ' ' || name.front() == '\t')) name.remove_prefix(1);
  while (!name.empty() && (name.back() == ' ' || name.back() == '\t')) name.remove_suffix(1);
  if (!name.empty() && name.front() == '/') name.remove_prefix(1);
  constexpr std::string_view kRoot = "fdm/jsbsim/";
  if (name.substr(0, kRoot.size()) == kRoot) name.remove_prefix(kRoot.size());
  std::string out;
  out.reserve(name.size());
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (name.substr(i, 3) == "[0]") {
      i += 2;
      continue;
    }
    out.push_back(name[i]);
  }
  return out;
}

PropId PropertyRegistry::define(std::string_view name, std::uint8_t flags, double initial,
                                SourceLoc origin) {
  auto key = canonical(name);
  auto it = index_.find(key);
  if (it != index_.end()) {
    auto& inf = info_[static_cast<std::size_t>(it->second)];
    if (!inf.defined) {
      inf.defined = true;
      inf.flags = flags;
      inf.initial = initial;
      inf.origin = std::move(origin);
    } else {
      inf.flags |= flags;
    }
    return it->second;
  }
  auto id = static_cast<PropId>(info_.size());
  info_.push_back(PropertyInfo{key, flags, true, false, initial, std::move(origin), -1});
  index_.emplace(std::move(key), id);
  return id;
}

PropId PropertyRegistry::reference(std::string_view name, const SourceLoc& where) {
  auto key = canonical(name);
  auto it = index_.find(key);
  if (it != index_.end()) return it->second;
  auto id = static_cast<PropId>(info_.size());
  info_.push_back(PropertyInfo{key, kReadWrite, false, false, 0.0, where, -1});
  index_.emplace(std::move(key), id);
  return id;
}

std::optional<PropId> PropertyRegistry::find(std::string_view name) const {
  auto it = index_.find(canonical(name));
  if (it == index_.end() || !info_[static_cast<std::size_t>(it->second)].defined)
    return std::nullopt;
  return it->second;
}

PropId PropertyRegistry::require(std::string_view name, const SourceLoc& where) const {
  auto id = find(name);
  if (!id) throw LoadError(where, "unknown property \"" + canonical(name) + "\"");
  return *id;
}

void PropertyRegistry::finalize() const {
  for (const auto& inf : info_)
    if (!inf.defined) throw LoadError(inf.origin, "unknown property \"" + inf.name + "\"");
}

std::vector<double> PropertyRegistry::initial_values() const {
  std::vector<double> v;
  v.reserve(info_.size());
  for (const auto& inf : info_) v.push_back(inf.initial);
  return v;
}

}  // namespace sortie
