#pragma once
// Text inside markup: the GraphML export and the viewer page's title escape
// it the same way.
#include <string>

namespace foresight::render {

// Escapes &, <, >, " and ' for XML and HTML text and attribute values;
// control characters other than tab, newline and return (which XML 1.0
// forbids) become spaces; UTF-8 passes through.
std::string xml_escape(const std::string& text);

}  // namespace foresight::render
