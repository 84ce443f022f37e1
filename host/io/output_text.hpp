#pragma once
/// Text that reaches JSON, CSV, SVG or HTML must be valid UTF-8: a file name or a
/// scenario attribute may hold any bytes, and a JSON writer that meets an invalid byte
/// throws (nlohmann::json type_error 316), an SVG with one is not XML.
#include <string>
#include <string_view>

namespace rtplan::host {

/// `text` with every byte that does not start or continue a valid UTF-8 sequence (also
/// overlong forms, surrogates and code points above U+10FFFF) replaced by U+FFFD.
std::string valid_utf8(std::string_view text);

/// `text` as valid UTF-8 with &, <, >, " and ' escaped: safe inside an XML, SVG or HTML
/// element or a quoted attribute.
std::string xml_escape(std::string_view text);

/// `text` as one quoted CSV field: valid UTF-8, in double quotes, each quote doubled.
std::string csv_quoted(std::string_view text);

/// JSON text made safe inside an HTML <script> element: "</" becomes "<\/" (the same
/// string to a JSON reader), so that no value can close the element.
std::string script_safe_json(std::string json);

}  // namespace rtplan::host
