#pragma once
// XML element tree read with Expat. Every element remembers the file and line it starts on so
// that any later compile error can name them.
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "libfdm/parse/error.h"

namespace sortie {

struct Element {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attrs;
  std::string text;  // character data directly inside this element, concatenated, raw
  std::vector<Element> children;
  SourceLoc loc;

  bool has_attr(std::string_view key) const;
  const std::string* attr(std::string_view key) const;  // nullptr when absent
  std::string attr_or(std::string_view key, std::string fallback) const;
  // Attribute parsed as a number (throws LoadError naming the attribute when it is not one).
  double attr_number(std::string_view key) const;
  double attr_number_or(std::string_view key, double fallback) const;

  const Element* child(std::string_view child_name) const;  // first child of that name
  std::vector<const Element*> children_named(std::string_view child_name) const;

  std::string trimmed_text() const;     // text with surrounding white space removed
  double number() const;                // text as one number
  std::vector<double> numbers() const;  // text as white-space separated numbers
  // Text as a number, converted from this element's unit= attribute (if any) to `target`. An
  // empty `target` reads the number as it is and ignores unit= (JSBSim's
  // FindElementValueAsNumber).
  double number_in(std::string_view target_unit) const;
  // Child's number converted to target unit; throws naming this element when absent.
  double child_number_in(std::string_view child_name, std::string_view target_unit) const;
  double child_number_in_or(std::string_view child_name, std::string_view target_unit,
                            double fallback) const;

  [[noreturn]] void fail(const std::string& message) const;
};

// Parse one XML file. Throws LoadError (file, line, Expat's reason) on malformed XML or a file
// that cannot be read.
Element parse_xml_file(const std::filesystem::path& path);
// Parse text held in memory; `display_name` stands for the file in messages.
Element parse_xml_string(std::string_view xml, const std::string& display_name);

// Parse a number the way the XML files write them (leading/trailing blanks allowed). Returns
// false when the text is not exactly one finite-or-infinite number.
bool parse_double(std::string_view text, double& out);

}  // namespace sortie
