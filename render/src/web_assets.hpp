#pragma once
// The viewer page's markup, script and style (render/web/), inlined into the
// library at build time by render/embed_web_assets.cmake.
#include <string_view>

namespace foresight::render {

// The bytes of render/web/<name> ("viewer.html", "viewer.css", "viewer.js"); empty for another name.
std::string_view web_asset(const char* name);

}  // namespace foresight::render
