#pragma once
/// The page of replay.html (markup, style and script), with %TITLE% and %DATA% for
/// replay_html to fill: one concept, the viewer, apart from the data it shows.

namespace rtplan::host {

/// The page with the placeholders %TITLE% (the escaped title, any number of times) and
/// %DATA% (the run as JSON, once).
const char* replay_page_template();

}  // namespace rtplan::host
