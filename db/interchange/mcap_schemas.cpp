#include "db/interchange/mcap_schemas.hpp"

#include <nlohmann/json.hpp>

#include "db/schema/trace_columns.hpp"

namespace s2d::db::mcap {
namespace {

using nlohmann::json;

json time_type() {
  return {{"type", "object"},
          {"title", "time"},
          {"properties",
           {{"sec", {{"type", "integer"}, {"minimum", 0}}},
            {"nsec", {{"type", "integer"}, {"minimum", 0}, {"maximum", 999999999}}}}}};
}

template <class Sample>
json columns_schema(const char* title, const char* description,
                    std::span<const TraceColumn<Sample>> columns) {
  json props = json::object();
  for (const auto& c : columns) {
    json p;
    switch (c.type) {
      case ColumnType::time_s:
        p = {{"type", "number"}, {"description", "trial time, s (the loop driver's clock)"}};
        break;
      case ColumnType::real:
        p = {{"type", "number"}};
        break;
      case ColumnType::integer:
      case ColumnType::upper_state:
        p = {{"type", "integer"}, {"minimum", c.min}, {"maximum", c.max}};
        break;
    }
    props[c.name] = p;
    if (c.type == ColumnType::upper_state)
      props["upper_state_name"] = {{"type", "string"}, {"description", "the upper state's name"}};
  }
  return {{"title", title},
          {"description", description},
          {"type", "object"},
          {"properties", props},
          {"required", {"t_s"}}};
}

}  // namespace

std::string telemetry_schema() {
  return columns_schema(kTelemetrySchemaName,
                        "One control-loop iteration as the agent saw and decided it. A field the trial did "
                        "not record, or a missing value, is absent from the message.",
                        telemetry_columns())
      .dump();
}

std::string truth_schema() {
  return columns_schema(kTruthSchemaName,
                        "The simulator's ground truth at one iteration (never seen by the agent).",
                        truth_columns())
      .dump();
}

std::string compressed_image_schema() {
  return json{{"title", kImageSchemaName},
              {"type", "object"},
              {"properties",
               {{"timestamp", time_type()},
                {"frame_id", {{"type", "string"}}},
                {"data", {{"type", "string"}, {"contentEncoding", "base64"}}},
                {"format", {{"type", "string"}}}}}}
      .dump();
}

std::string log_schema() {
  json levels = json::array();
  const char* names[] = {"UNKNOWN", "DEBUG", "INFO", "WARNING", "ERROR", "FATAL"};
  for (int i = 0; i < 6; ++i) levels.push_back({{"title", names[i]}, {"const", i}});
  return json{{"title", kLogSchemaName},
              {"type", "object"},
              {"properties",
               {{"timestamp", time_type()},
                {"level", {{"type", "integer"}, {"oneOf", levels}}},
                {"message", {{"type", "string"}}},
                {"name", {{"type", "string"}}},
                {"file", {{"type", "string"}}},
                {"line", {{"type", "integer"}, {"minimum", 0}}}}}}
      .dump();
}

std::string event_schema() {
  const json kv = {{"type", "object"},
                   {"properties", {{"key", {{"type", "string"}}}, {"value", {{"type", "string"}}}}}};
  return json{{"title", kEventSchemaName},
              {"type", "object"},
              {"properties",
               {{"start_time", time_type()},
                {"end_time", time_type()},
                {"metadata", {{"type", "array"}, {"items", kv}}}}},
              {"required", {"start_time", "end_time"}}}
      .dump();
}

}  // namespace s2d::db::mcap
