#pragma once
// The property registry: every named quantity of a model (JSBSim's property tree) gets one slot
// in State::v when the model is compiled. Names are resolved here, once; the step loop only
// indexes arrays. A name may be referenced before it is defined (an aero function reading an FCS
// output declared later); finalize() then fails on any reference nobody defined.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "libfdm/parse/error.h"

namespace sortie {

using PropId = std::int32_t;
inline constexpr PropId kNoProp = -1;

enum PropFlags : std::uint8_t {
  kRead = 1,
  kWrite = 2,
  kReadWrite = kRead | kWrite,
};

struct PropertyInfo {
  std::string name;  // canonical: no leading '/', no "fdm/jsbsim/", no "[0]"
  std::uint8_t flags = kReadWrite;
  bool defined = false;  // false while only referenced
  bool persistent = false;
  double initial = 0.0;
  SourceLoc origin;  // where it was defined, or first referenced
  // Index into the simulation's setter table when writing this property from a script or the
  // command line must also change the physical state (e.g. position/h-sl-ft); -1 otherwise.
  int setter = -1;
};

// A number in a model file carrying JSBSim's dispersion= attribute (dispersion.h). It is compiled
// into a hidden slot whose initial value is the nominal, so that a campaign disperses it by writing
// the slot; outside a campaign the nominal holds.
struct Dispersible {
  PropId slot = kNoProp;
  std::string element;      // element name and context, e.g. "mass_balance/ixx"
  SourceLoc origin;         // file:line of the element
  double nominal = 0.0;     // in `unit`
  double dispersion = 0.0;  // JSBSim's D, in `unit`
  std::string type;         // gaussian | uniform | gaussiansigned | uniformsigned
  std::string unit;         // unit the slot holds (JSBSim internal), empty when none
};

class PropertyRegistry {
 public:
  // "/fdm/jsbsim/a/b[0]/c" -> "a/b/c"; "a[2]" stays "a[2]".
  static std::string canonical(std::string_view name);

  // Define a property. Defining an existing name again returns the same slot (JSBSim ties many
  // properties from several places); flags are merged and a later initial value wins only when
  // `initial` is given through set_initial().
  PropId define(std::string_view name, std::uint8_t flags = kReadWrite, double initial = 0.0,
                SourceLoc origin = {});
  // Reference a property that someone must define by finalize().
  PropId reference(std::string_view name, const SourceLoc& where);

  std::optional<PropId> find(std::string_view name) const;
  // Find a defined property or throw LoadError("unknown property ...") at `where`.
  PropId require(std::string_view name, const SourceLoc& where) const;

  void set_initial(PropId id, double value) { info_[static_cast<size_t>(id)].initial = value; }
  void set_setter(PropId id, int setter) { info_[static_cast<size_t>(id)].setter = setter; }
  void set_persistent(PropId id) { info_[static_cast<size_t>(id)].persistent = true; }

  // Throw for the first property that was referenced but never defined.
  void finalize() const;

  const PropertyInfo& info(PropId id) const { return info_[static_cast<size_t>(id)]; }
  std::size_t size() const { return info_.size(); }
  std::vector<double> initial_values() const;

  void add_dispersible(Dispersible d) { dispersibles_.push_back(std::move(d)); }
  const std::vector<Dispersible>& dispersibles() const { return dispersibles_; }

 private:
  std::vector<PropertyInfo> info_;
  std::vector<Dispersible> dispersibles_;
  std::unordered_map<std::string, PropId> index_;
};

}  // namespace sortie
