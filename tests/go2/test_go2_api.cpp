// The Go2 RPC protocol: api ids, parameter JSON both ways, identity echo, wire conversion.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "shared/go2/go2_api.hpp"
#include "unitree_api.h"

using namespace s2d;
using namespace s2d::go2;

TEST(Go2Api, ApiIdsAreUnitreesNumbers) {
  // Unitree SDK2 sport_api.hpp numbers, written out independently of the header's constants.
  EXPECT_EQ(sport_api_id(SportCommandKind::damp), 1001);
  EXPECT_EQ(sport_api_id(SportCommandKind::balance_stand), 1002);
  EXPECT_EQ(sport_api_id(SportCommandKind::stop_move), 1003);
  EXPECT_EQ(sport_api_id(SportCommandKind::stand_up), 1004);
  EXPECT_EQ(sport_api_id(SportCommandKind::move), 1008);
  EXPECT_EQ(videohub_image_request(5).api_id, 1001);
}

TEST(Go2Api, MoveRequestIsNoReplyWithXyzJson) {
  const Request r = sport_request(77, {SportCommandKind::move, 0.3, -0.1, 0.5});
  EXPECT_EQ(r.id, 77);
  EXPECT_EQ(r.api_id, 1008);
  EXPECT_TRUE(r.noreply);
  EXPECT_EQ(r.lease_id, 0);
  EXPECT_EQ(r.priority, 0);
  EXPECT_TRUE(r.binary.empty());
  const auto j = nlohmann::json::parse(r.parameter);
  ASSERT_EQ(j.size(), 3u);
  EXPECT_DOUBLE_EQ(j.at("x").get<double>(), 0.3);
  EXPECT_DOUBLE_EQ(j.at("y").get<double>(), -0.1);
  EXPECT_DOUBLE_EQ(j.at("z").get<double>(), 0.5);
}

TEST(Go2Api, OtherRequestsExpectAReplyAndSendEmptyObject) {
  for (auto k : {SportCommandKind::stop_move, SportCommandKind::stand_up, SportCommandKind::balance_stand,
                 SportCommandKind::damp}) {
    const Request r = sport_request(1, {k, 0, 0, 0});
    EXPECT_FALSE(r.noreply) << to_string(k);
    EXPECT_EQ(r.parameter, "{}");
  }
}

TEST(Go2Api, NonFiniteMoveIsNeverEncoded) {
  EXPECT_THROW(sport_request(1, {SportCommandKind::move, NAN, 0, 0}), std::invalid_argument);
  EXPECT_THROW(sport_request(1, {SportCommandKind::move, 0, INFINITY, 0}), std::invalid_argument);
}

TEST(Go2Api, ParsesWhatTheClientSends) {
  const SportCommand c{SportCommandKind::move, 0.25, 0.05, -0.4};
  const Request r = sport_request(1, c);
  const SportRequestParse p = parse_sport_request(r.api_id, r.parameter);
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_EQ(p.command.kind, SportCommandKind::move);
  EXPECT_DOUBLE_EQ(p.command.vx_mps, 0.25);
  EXPECT_DOUBLE_EQ(p.command.vy_mps, 0.05);
  EXPECT_DOUBLE_EQ(p.command.vyaw_rps, -0.4);
}

TEST(Go2Api, ParsesPythonStyleMoveJson) {
  // As unitree_sdk2py's json.dumps writes it (spaces, integers).
  const SportRequestParse p = parse_sport_request(1008, R"({"x": 1, "y": 0.0, "z": -2})");
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_DOUBLE_EQ(p.command.vx_mps, 1.0);
  EXPECT_DOUBLE_EQ(p.command.vyaw_rps, -2.0);
}

TEST(Go2Api, RejectsBadMoveParameters) {
  struct Case {
    const char* json;
    const char* must_name;
  };
  const Case cases[] = {
      {R"({"x":0.1,"y":0})", "\"z\""},         // missing key
      {R"({"x":NaN,"y":0,"z":0})", "JSON"},    // Python's json.dumps(nan): not JSON
      {R"({"x":1e400,"y":0,"z":0})", "JSON"},  // out of double range
      {R"({"x":"fast","y":0,"z":0})", "\"x\""},
      {R"([0.1,0,0])", "valid JSON object"},
      {"", "valid JSON object"},
      {R"({"x":0.1,)", "valid JSON object"},
  };
  for (const Case& c : cases) {
    const SportRequestParse p = parse_sport_request(1008, c.json);
    EXPECT_FALSE(p.ok) << c.json;
    EXPECT_EQ(p.code, 3204) << c.json;
    EXPECT_NE(p.error.find(c.must_name), std::string::npos) << c.json << " -> " << p.error;
  }
}

TEST(Go2Api, UnknownApiIsNotImplemented) {
  const SportRequestParse p = parse_sport_request(1016, "{}");  // Hello: real, but not served here
  EXPECT_FALSE(p.ok);
  EXPECT_EQ(p.code, 3203);
  EXPECT_NE(p.error.find("1016"), std::string::npos);
}

TEST(Go2Api, ArgumentlessCommandsAcceptEmptyOrObject) {
  EXPECT_TRUE(parse_sport_request(1003, "").ok);
  EXPECT_TRUE(parse_sport_request(1003, "{}").ok);
  EXPECT_EQ(parse_sport_request(1004, "{}").command.kind, SportCommandKind::stand_up);
  EXPECT_EQ(parse_sport_request(1002, "{}").command.kind, SportCommandKind::balance_stand);
  EXPECT_EQ(parse_sport_request(1001, "{}").command.kind, SportCommandKind::damp);
  EXPECT_FALSE(parse_sport_request(1003, "not json").ok);
}

TEST(Go2Api, ResponseEchoesIdentity) {
  Request req;
  req.id = 123456789012345;
  req.api_id = 1004;
  const Response r = make_response(req, 0, "{}");
  EXPECT_EQ(r.id, req.id);
  EXPECT_EQ(r.api_id, 1004);
  EXPECT_EQ(r.code, 0);
}

TEST(Go2Api, WireRoundTripKeepsEveryField) {
  Request req = sport_request(-9, {SportCommandKind::move, 0.1, 0.2, 0.3});
  req.lease_id = 4;
  req.priority = 2;
  req.binary = {1, 2, 250};
  unitree_api_msg_dds__Request_ w;
  to_wire(req, w);
  EXPECT_EQ(w.header.identity.api_id, 1008);
  EXPECT_TRUE(w.header.policy.noreply);
  const Request back = from_wire(w);
  EXPECT_EQ(back.id, -9);
  EXPECT_EQ(back.api_id, 1008);
  EXPECT_EQ(back.lease_id, 4);
  EXPECT_EQ(back.priority, 2);
  EXPECT_TRUE(back.noreply);
  EXPECT_EQ(back.parameter, req.parameter);
  EXPECT_EQ(back.binary, req.binary);

  Response resp = make_response(req, 3203, "nope");
  resp.binary = {0xff, 0xd8};
  unitree_api_msg_dds__Response_ rw;
  to_wire(resp, rw);
  const Response rback = from_wire(rw);
  EXPECT_EQ(rback.id, -9);
  EXPECT_EQ(rback.api_id, 1008);
  EXPECT_EQ(rback.code, 3203);
  EXPECT_EQ(rback.data, "nope");
  EXPECT_EQ(rback.binary, resp.binary);
}

TEST(Go2Api, NullStringsReadAsEmpty) {
  unitree_api_msg_dds__Request_ w{};
  const Request r = from_wire(w);
  EXPECT_EQ(r.parameter, "");
  EXPECT_TRUE(r.binary.empty());
}
