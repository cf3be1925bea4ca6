// JSON text in and out, through functions compiled once here. nlohmann/json's parser and
// serializer are templates that cost each unit instantiating them one to two seconds of compile
// time (GCC 12, -O2); a dozen units read or write a handful of small files with them. Units
// still use nlohmann::json directly to walk and build values, which is cheap.
#pragma once

#include <nlohmann/json.hpp>

#include <iosfwd>
#include <string>
#include <string_view>

namespace shadelab {

// Parse a JSON text or stream. Errors throw what nlohmann::json::parse throws (parse_error,
// with the byte offset), so each caller words its own message.
[[nodiscard]] nlohmann::json parse_json(std::string_view text);
[[nodiscard]] nlohmann::json parse_json(std::istream& in);
// The same, keeping the keys in the order they are written.
[[nodiscard]] nlohmann::ordered_json parse_ordered_json(std::istream& in);

// The text of a value, indented `indent` spaces a level (-1: all on one line). Bytes that are
// not UTF-8 in a string (a student's output, say) become U+FFFD instead of throwing.
[[nodiscard]] std::string json_text(const nlohmann::json& value, int indent = 2);
[[nodiscard]] std::string json_text(const nlohmann::ordered_json& value, int indent = 2);

}  // namespace shadelab
