// JSON documents for the machine-readable outputs (JSON, SARIF), built with
// nlohmann-json. Keys keep their insertion order, so that the output reads in
// the order docs/json-format.md gives.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace setplay::driver {

using Json = nlohmann::ordered_json;

// The document with two-space indentation and a final newline. A string that
// is not valid UTF-8 (a name from a hostile binary playbook, a file name in
// another encoding) has each invalid byte replaced by U+FFFD: RFC 8259 JSON
// is UTF-8, and a consumer must be able to parse whatever the tool prints.
std::string to_text(const Json& document);

}  // namespace setplay::driver
