// The Go2's RPC protocol in one place (go2-dds-interface.md section 3): the sport service's api ids and
// parameter JSON, the videohub image call, and the Request_/Response_ envelope as plain C++ values.
// Both sides use it: s2d-sim serves the requests, the agent's go2 backend sends them.
// The generated C structs are only forward-declared here; to_wire/from_wire convert.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "shared/robot/robot_io.hpp"

struct unitree_api_msg_dds__Request_;
struct unitree_api_msg_dds__Response_;

namespace s2d::go2 {

// Sport service api ids (SDK2 go2/sport/sport_api.hpp).
namespace sport_api {
inline constexpr std::int64_t kDamp = 1001;
inline constexpr std::int64_t kBalanceStand = 1002;
inline constexpr std::int64_t kStopMove = 1003;
inline constexpr std::int64_t kStandUp = 1004;
inline constexpr std::int64_t kMove = 1008;
}  // namespace sport_api

// Videohub service: one JPEG of the front camera in Response_.binary.
namespace videohub_api {
inline constexpr std::int64_t kGetImageSample = 1001;
}

// Response status codes (SDK2 robot/internal error list).
namespace status_code {
inline constexpr std::int32_t kOk = 0;
inline constexpr std::int32_t kServerInternal = 3202;
inline constexpr std::int32_t kApiNotImplemented = 3203;  // unknown api_id
inline constexpr std::int32_t kBadParameter = 3204;       // parameter JSON missing, malformed or not finite
}  // namespace status_code

// A Request_ as values (owns its strings).
struct Request {
  std::int64_t id = 0;  // unique request id; the response echoes it
  std::int64_t api_id = 0;
  std::int64_t lease_id = 0;  // 0: no lease
  std::int32_t priority = 0;
  bool noreply = false;   // fire-and-forget: the server sends no response
  std::string parameter;  // JSON
  std::vector<std::uint8_t> binary;
};

// A Response_ as values (owns its strings).
struct Response {
  std::int64_t id = 0;      // echoes Request::id
  std::int64_t api_id = 0;  // echoes Request::api_id
  std::int32_t code = status_code::kOk;
  std::string data;                  // reply JSON
  std::vector<std::uint8_t> binary;  // videohub: the JPEG
};

std::int64_t sport_api_id(SportCommandKind k);
// The parameter JSON as Unitree's clients send it: Move {"x":vx,"y":vy,"z":vyaw}, otherwise "{}".
// Throws std::invalid_argument if a Move velocity is NaN or infinite (never put one on the wire).
std::string sport_parameter_json(const SportCommand& c);
// The request for one sport command: Move goes out noreply (as the SDK's Move), the rest expect a reply.
Request sport_request(std::int64_t request_id, const SportCommand& c);

// What a sport request asks for, or why it cannot be served.
struct SportRequestParse {
  bool ok = false;
  SportCommand command;                  // valid when ok
  std::int32_t code = status_code::kOk;  // kApiNotImplemented | kBadParameter when !ok
  std::string error;                     // one line naming the api id or the key, when !ok
};
// Validates api id and parameter: Move needs finite numbers "x", "y", "z"; the other commands accept
// "" or any JSON object. Never throws.
SportRequestParse parse_sport_request(std::int64_t api_id, const std::string& parameter);

// The reply to a request: identity echoed.
Response make_response(const Request& req, std::int32_t code, std::string data = {});

Request videohub_image_request(std::int64_t request_id);

// Points `out`'s members at `in`'s storage (no copies): `out` is valid to write while `in` lives and
// is unchanged. Never dds_free `out`.
void to_wire(const Request& in, unitree_api_msg_dds__Request_& out);
void to_wire(const Response& in, unitree_api_msg_dds__Response_& out);
// Deep copies out of a received sample (a null string reads as "").
Request from_wire(const unitree_api_msg_dds__Request_& in);
Response from_wire(const unitree_api_msg_dds__Response_& in);

}  // namespace s2d::go2
