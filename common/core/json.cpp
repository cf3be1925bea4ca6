#include "common/core/json.hpp"

#include <istream>

namespace shadelab {

nlohmann::json parse_json(std::string_view text) {
  return nlohmann::json::parse(text.begin(), text.end());
}

nlohmann::json parse_json(std::istream& in) {
  return nlohmann::json::parse(in);
}

nlohmann::ordered_json parse_ordered_json(std::istream& in) {
  return nlohmann::ordered_json::parse(in);
}

std::string json_text(const nlohmann::json& value, int indent) {
  return value.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string json_text(const nlohmann::ordered_json& value, int indent) {
  return value.dump(indent, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

}  // namespace shadelab
