#include "libfdm/model/dispersion.h"

#include "libfdm/parse/units.h"

namespace sortie {

namespace {

Dispersible read_dispersion(const Element& el, std::string_view context, double nominal,
                            std::string_view unit) {
  Dispersible d;
  d.element = std::string(context);
  d.origin = el.loc;
  d.nominal = nominal;
  d.unit = std::string(unit);
  d.type = el.attr_or("type", "gaussian");
  if (d.type != "gaussian" && d.type != "uniform" && d.type != "gaussiansigned" &&
      d.type != "uniformsigned")
    el.fail("unknown dispersion type \"" + d.type +
            "\" (gaussian, uniform, gaussiansigned or uniformsigned)");
  double D = el.attr_number("dispersion");
  if (const std::string* given = el.attr("unit"); given && !unit.empty())
    D = convert_units(D, *given, unit, el.loc);
  if (!(D >= 0.0)) el.fail("dispersion= must not be negative");
  d.dispersion = D;
  return d;
}

}  // namespace

PropId dispersed_slot(PropertyRegistry& props, const Element& el, std::string_view context,
                      double nominal, std::string_view unit) {
  if (!el.has_attr("dispersion")) return kNoProp;
  Dispersible d = read_dispersion(el, context, nominal, unit);
  const std::string name = "dispersion/" + std::to_string(props.dispersibles().size());
  d.slot = props.define(name, kReadWrite, nominal, el.loc);
  props.add_dispersible(std::move(d));
  return props.dispersibles().back().slot;
}

void record_dispersion(PropertyRegistry& props, const Element& el, std::string_view context,
                       PropId slot, double nominal, std::string_view unit) {
  if (!el.has_attr("dispersion")) return;
  Dispersible d = read_dispersion(el, context, nominal, unit);
  d.slot = slot;
  props.add_dispersible(std::move(d));
}

}  // namespace sortie
