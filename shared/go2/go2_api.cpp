#include "shared/go2/go2_api.hpp"

#include <fmt/format.h>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "unitree_api.h"

namespace s2d::go2 {

std::int64_t sport_api_id(SportCommandKind k) {
  switch (k) {
    case SportCommandKind::move:
      return sport_api::kMove;
    case SportCommandKind::stop_move:
      return sport_api::kStopMove;
    case SportCommandKind::stand_up:
      return sport_api::kStandUp;
    case SportCommandKind::balance_stand:
      return sport_api::kBalanceStand;
    case SportCommandKind::damp:
      return sport_api::kDamp;
  }
  throw std::invalid_argument("sport_api_id: unknown SportCommandKind");
}

std::string sport_parameter_json(const SportCommand& c) {
  if (c.kind != SportCommandKind::move) return "{}";
  if (!std::isfinite(c.vx_mps) || !std::isfinite(c.vy_mps) || !std::isfinite(c.vyaw_rps))
    throw std::invalid_argument(
        fmt::format("Move velocity not finite: x={} y={} z={}", c.vx_mps, c.vy_mps, c.vyaw_rps));
  nlohmann::json j{{"x", c.vx_mps}, {"y", c.vy_mps}, {"z", c.vyaw_rps}};
  return j.dump();
}

Request sport_request(std::int64_t request_id, const SportCommand& c) {
  Request r;
  r.id = request_id;
  r.api_id = sport_api_id(c.kind);
  r.noreply = c.kind == SportCommandKind::move;
  r.parameter = sport_parameter_json(c);
  return r;
}

namespace {

SportRequestParse fail(std::int32_t code, std::string why) {
  SportRequestParse p;
  p.code = code;
  p.error = std::move(why);
  return p;
}

}  // namespace

SportRequestParse parse_sport_request(std::int64_t api_id, const std::string& parameter) {
  SportCommand c;
  switch (api_id) {
    case sport_api::kMove:
      c.kind = SportCommandKind::move;
      break;
    case sport_api::kStopMove:
      c.kind = SportCommandKind::stop_move;
      break;
    case sport_api::kStandUp:
      c.kind = SportCommandKind::stand_up;
      break;
    case sport_api::kBalanceStand:
      c.kind = SportCommandKind::balance_stand;
      break;
    case sport_api::kDamp:
      c.kind = SportCommandKind::damp;
      break;
    default:
      return fail(status_code::kApiNotImplemented, fmt::format("sport api_id {} not implemented", api_id));
  }
  if (c.kind != SportCommandKind::move && parameter.empty()) return {true, c, status_code::kOk, {}};
  // No exceptions: a hostile parameter (NaN literal, truncated text) is a parse error, not a crash.
  const nlohmann::json j = nlohmann::json::parse(parameter, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    return fail(status_code::kBadParameter,
                fmt::format("api {}: parameter is not a valid JSON object", api_id));
  if (c.kind == SportCommandKind::move) {
    double v[3];
    const char* keys[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
      const auto it = j.find(keys[i]);
      if (it == j.end())
        return fail(status_code::kBadParameter, fmt::format("Move: missing key \"{}\"", keys[i]));
      if (!it->is_number())
        return fail(status_code::kBadParameter, fmt::format("Move: key \"{}\" is not a number", keys[i]));
      v[i] = it->get<double>();
      if (!std::isfinite(v[i]))
        return fail(status_code::kBadParameter, fmt::format("Move: key \"{}\" is not finite", keys[i]));
    }
    c.vx_mps = v[0];
    c.vy_mps = v[1];
    c.vyaw_rps = v[2];
  }
  return {true, c, status_code::kOk, {}};
}

Response make_response(const Request& req, std::int32_t code, std::string data) {
  Response r;
  r.id = req.id;
  r.api_id = req.api_id;
  r.code = code;
  r.data = std::move(data);
  return r;
}

Request videohub_image_request(std::int64_t request_id) {
  Request r;
  r.id = request_id;
  r.api_id = videohub_api::kGetImageSample;
  return r;  // parameter and binary empty (SDK2/PY _CallBinary)
}

namespace {

void point_at(const std::vector<std::uint8_t>& v, dds_sequence_octet& seq) {
  seq._maximum = static_cast<std::uint32_t>(v.size());
  seq._length = static_cast<std::uint32_t>(v.size());
  seq._buffer = const_cast<std::uint8_t*>(v.data());
  seq._release = false;
}

std::vector<std::uint8_t> copy_seq(const dds_sequence_octet& seq) {
  if (seq._buffer == nullptr || seq._length == 0) return {};
  return {seq._buffer, seq._buffer + seq._length};
}

}  // namespace

void to_wire(const Request& in, unitree_api_msg_dds__Request_& out) {
  out = {};
  out.header.identity.id = in.id;
  out.header.identity.api_id = in.api_id;
  out.header.lease.id = in.lease_id;
  out.header.policy.priority = in.priority;
  out.header.policy.noreply = in.noreply;
  out.parameter = const_cast<char*>(in.parameter.c_str());
  point_at(in.binary, out.binary);
}

void to_wire(const Response& in, unitree_api_msg_dds__Response_& out) {
  out = {};
  out.header.identity.id = in.id;
  out.header.identity.api_id = in.api_id;
  out.header.status.code = in.code;
  out.data = const_cast<char*>(in.data.c_str());
  point_at(in.binary, out.binary);
}

Request from_wire(const unitree_api_msg_dds__Request_& in) {
  Request r;
  r.id = in.header.identity.id;
  r.api_id = in.header.identity.api_id;
  r.lease_id = in.header.lease.id;
  r.priority = in.header.policy.priority;
  r.noreply = in.header.policy.noreply;
  r.parameter = in.parameter ? in.parameter : "";
  r.binary = copy_seq(in.binary);
  return r;
}

Response from_wire(const unitree_api_msg_dds__Response_& in) {
  Response r;
  r.id = in.header.identity.id;
  r.api_id = in.header.identity.api_id;
  r.code = in.header.status.code;
  r.data = in.data ? in.data : "";
  r.binary = copy_seq(in.binary);
  return r;
}

}  // namespace s2d::go2
