#pragma once
// The view page: tools/view/page/view.html.in with the page's CSS, JavaScript, the run's
// description (JSON) and its packed arrays (base64, view/view_data.hpp) put in. One file
// that needs nothing else: no network (its Content-Security-Policy forbids every fetch),
// no server, no other file.
#include <string>
#include <string_view>

#include "view/view_data.hpp"

namespace formsim::view {

/// The bytes of view.html for `data`.
std::string pageHtml(const ViewData& data);

/// RFC 4648 base64 (with '=' padding) of `bytes`.
std::string base64(std::string_view bytes);

namespace assets {
// The files of tools/view/page/, embedded at build time (embed_files.cmake).
std::string_view htmlTemplate();
std::string_view css();
std::string_view js();
}  // namespace assets

}  // namespace formsim::view
