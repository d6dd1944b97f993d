#include "libfdm/parse/element.h"

#include <expat.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>

#include "libfdm/parse/units.h"

namespace sortie {

namespace {

std::string_view trim_view(std::string_view s) {
  const char* ws = " \t\r\n";
  auto b = s.find_first_not_of(ws);
  if (b == std::string_view::npos) return {};
  auto e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

struct ParseContext {
  XML_Parser parser;
  std::string file;
  std::vector<Element*> stack;
  Element root;
  bool have_root = false;
};

void on_start(void* data, const XML_Char* name, const XML_Char** atts) {
  auto* ctx = static_cast<ParseContext*>(data);
  Element* target;
  if (ctx->stack.empty()) {
    target = &ctx->root;
    ctx->have_root = true;
  } else {
    ctx->stack.back()->children.emplace_back();
    target = &ctx->stack.back()->children.back();
  }
  target->name = name;
  target->loc = {ctx->file, static_cast<int>(XML_GetCurrentLineNumber(ctx->parser))};
  for (int i = 0; atts[i] != nullptr; i += 2) target->attrs.emplace_back(atts[i], atts[i + 1]);
  ctx->stack.push_back(target);
}

void on_end(void* data, const XML_Char*) {
  auto* ctx = static_cast<ParseContext*>(data);
  ctx->stack.pop_back();
}

void on_text(void* data, const XML_Char* s, int len) {
  auto* ctx = static_cast<ParseContext*>(data);
  if (!ctx->stack.empty()) ctx->stack.back()->text.append(s, static_cast<size_t>(len));
}

struct ParserDeleter {
  void operator()(XML_ParserStruct* p) const { XML_ParserFree(p); }
};

}  // namespace

bool parse_double(std::string_view text, double& out) {
  auto t = trim_view(text);
  if (t.empty()) return false;
  std::string buf(t);
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(buf.c_str(), &end);
  if (end != buf.c_str() + buf.size()) return false;
  if (std::isnan(v)) return false;
  out = v;
  return true;
}

Element parse_xml_string(std::string_view xml, const std::string& display_name) {
  std::unique_ptr<XML_ParserStruct, ParserDeleter> parser(XML_ParserCreate(nullptr));
  ParseContext ctx{parser.get(), display_name, {}, {}, false};
  XML_SetUserData(parser.get(), &ctx);
  XML_SetElementHandler(parser.get(), on_start, on_end);
  XML_SetCharacterDataHandler(parser.get(), on_text);
  if (XML_Parse(parser.get(), xml.data(), static_cast<int>(xml.size()), XML_TRUE) ==
      XML_STATUS_ERROR) {
    int line = static_cast<int>(XML_GetCurrentLineNumber(parser.get()));
    throw LoadError({display_name, line}, std::string("malformed XML: ") +
                                              XML_ErrorString(XML_GetErrorCode(parser.get())));
  }
  if (!ctx.have_root) throw LoadError({display_name, 1}, "XML document has no root element");
  return std::move(ctx.root);
}

Element parse_xml_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LoadError({path.string(), 0}, "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_xml_string(ss.str(), path.string());
}

bool Element::has_attr(std::string_view key) const { return attr(key) != nullptr; }

const std::string* Element::attr(std::string_view key) const {
  for (const auto& [k, v] : attrs)
    if (k == key) return &v;
  return nullptr;
}

std::string Element::attr_or(std::string_view key, std::string fallback) const {
  const auto* v = attr(key);
  return v ? *v : std::move(fallback);
}

double Element::attr_number(std::string_view key) const {
  const auto* v = attr(key);
  if (!v) fail("<" + name + "> needs attribute '" + std::string(key) + "'");
  double out;
  if (!parse_double(*v, out))
    fail("attribute " + std::string(key) + "=\"" + *v + "\" of <" + name + "> is not a number");
  return out;
}

double Element::attr_number_or(std::string_view key, double fallback) const {
  return has_attr(key) ? attr_number(key) : fallback;
}

const Element* Element::child(std::string_view child_name) const {
  for (const auto& c : children)
    if (c.name == child_name) return &c;
  return nullptr;
}

std::vector<const Element*> Element::children_named(std::string_view child_name) const {
  std::vector<const Element*> out;
  for (const auto& c : children)
    if (c.name == child_name) out.push_back(&c);
  return out;
}

std::string Element::trimmed_text() const { return std::string(trim_view(text)); }

double Element::number() const {
  double out;
  if (!parse_double(text, out))
    fail("<" + name + "> should hold a number, found \"" + trimmed_text() + "\"");
  return out;
}

std::vector<double> Element::numbers() const {
  std::vector<double> out;
  std::istringstream ss(text);
  std::string tok;
  while (ss >> tok) {
    double v;
    if (!parse_double(tok, v)) fail("<" + name + "> holds \"" + tok + "\", which is not a number");
    out.push_back(v);
  }
  return out;
}

double Element::number_in(std::string_view target_unit) const {
  double v = number();
  // No target unit: JSBSim reads the number with FindElementValueAsNumber, which never looks at
  // unit= (eng_PegasusXc's <starter-torque unit="LB*FT">, a unit JSBSim does not know).
  if (target_unit.empty()) return v;
  const auto* u = attr("unit");
  if (!u || u->empty()) return v;
  return convert_units(v, *u, target_unit, loc);
}

double Element::child_number_in(std::string_view child_name, std::string_view target_unit) const {
  const auto* c = child(child_name);
  if (!c) fail("<" + name + "> needs a <" + std::string(child_name) + "> element");
  return c->number_in(target_unit);
}

double Element::child_number_in_or(std::string_view child_name, std::string_view target_unit,
                                   double fallback) const {
  const auto* c = child(child_name);
  return c ? c->number_in(target_unit) : fallback;
}

void Element::fail(const std::string& message) const { throw LoadError(loc, message); }

}  // namespace sortie
