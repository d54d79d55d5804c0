// Internal to db/: the JSON Schemas of the exported channels. Telemetry and ground truth list every
// column of db/schema/trace_columns.hpp (numbers as "number", integer fields as "integer"), so Foxglove
// and PlotJuggler plot each field by its column name. The ROI, the events and the annotations use
// Foxglove's own schemas (foxglove.CompressedImage, foxglove.Log, foxglove.Event), which Foxglove
// recognises by their names.
#pragma once
#include <string>

namespace s2d::db::mcap {

inline constexpr const char* kTelemetrySchemaName = "s2d.Telemetry";
inline constexpr const char* kTruthSchemaName = "s2d.Truth";
inline constexpr const char* kImageSchemaName = "foxglove.CompressedImage";
inline constexpr const char* kLogSchemaName = "foxglove.Log";
inline constexpr const char* kEventSchemaName = "foxglove.Event";

std::string telemetry_schema();
std::string truth_schema();
std::string compressed_image_schema();
std::string log_schema();
std::string event_schema();

}  // namespace s2d::db::mcap
