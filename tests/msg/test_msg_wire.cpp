// Unitree's wire types as Cyclone serializes them (domain 100 belongs to this file): XCDR1 payload
// sizes and offsets from go2-dds-interface.md section 2, registered type names, @final, and the XTypes
// type identifiers SDK2 (idlc-cxx 0.10.2) generated for the same types — if those hashes are equal,
// Cyclone's assignability check against the robot's endpoints sees the identical type.
#include <gtest/gtest.h>

#include <dds/ddsi/ddsi_serdata.h>
#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "ros2_types.h"
#include "shared/dds/dds.hpp"
#include "unitree_api.h"
#include "unitree_go.h"

using namespace s2d::dds;
using Bytes = std::vector<std::uint8_t>;

namespace {

constexpr int kDomain = 100;

// The serialized form of `sample` exactly as a Cyclone writer puts it on the wire: written on a
// writer, taken raw (dds_takecdr) from a reader of the same participant. Includes the 4-byte
// encapsulation header.
Bytes serialize(const dds_topic_descriptor_t& desc, const void* sample) {
  static Participant pp(kDomain);
  std::string topic = std::string("s2d_test/") + desc.m_typename;
  std::replace(topic.begin(), topic.end(), ':', '_');  // "::" is not allowed in topic names
  const dds_entity_t t = make_topic(pp, desc, topic);
  Qos q(reliable_volatile(1));
  Entity r(check(dds_create_reader(pp.get(), t, q.get(), nullptr), "dds_create_reader"));
  Entity w(check(dds_create_writer(pp.get(), t, q.get(), nullptr), "dds_create_writer"));
  check(dds_write(w.get(), sample), "dds_write");
  struct ddsi_serdata* sd = nullptr;
  dds_sample_info_t info;
  Bytes out;
  for (int i = 0; i < 100 && out.empty(); ++i) {
    if (dds_takecdr(r.get(), &sd, 1, &info, DDS_ANY_STATE) == 1) {
      out.resize(ddsi_serdata_size(sd));
      ddsi_serdata_to_ser(sd, 0, out.size(), out.data());
      ddsi_serdata_unref(sd);
    } else {
      dds_sleepfor(DDS_MSECS(10));
    }
  }
  return out;
}

// The payload without the encapsulation header and without the trailing alignment padding, whose
// length (0-3) the two low bits of the header's options field give (XTypes 1.3, 7.6.3.1.2).
Bytes payload(const Bytes& cdr) {
  if (cdr.size() < 4) return {};
  const std::size_t padding = cdr[3] & 0x3;
  return Bytes(cdr.begin() + 4, cdr.end() - static_cast<std::ptrdiff_t>(padding));
}

bool contains(const dds_type_meta_ser& blob, const Bytes& needle) {
  const auto* b = blob.data;
  return std::search(b, b + blob.sz, needle.begin(), needle.end()) != b + blob.sz;
}

}  // namespace

TEST(MsgWire, SportModeStateIs512BytesOfXcdr1LittleEndian) {
  unitree_go_msg_dds__SportModeState_ s{};
  const Bytes cdr = serialize(unitree_go_msg_dds__SportModeState__desc, &s);
  ASSERT_EQ(cdr.size(), 4u + 512u);
  // Encapsulation CDR_LE (0x0001): plain XCDR1, as the robot's Cyclone 0.10.2 sends it.
  EXPECT_EQ(cdr[0], 0x00);
  EXPECT_EQ(cdr[1], 0x01);
}

TEST(MsgWire, LowStateIs1176BytesWithFootForceAt1080) {
  unitree_go_msg_dds__LowState_ s{};
  s.foot_force[0] = 0x1a2b;
  s.foot_force[1] = 0x3c4d;
  s.foot_force[2] = 0x5e6f;
  s.foot_force[3] = 0x7081;
  const Bytes p = payload(serialize(unitree_go_msg_dds__LowState__desc, &s));
  ASSERT_EQ(p.size(), 1176u);
  const Bytes needle{0x2b, 0x1a, 0x4d, 0x3c, 0x6f, 0x5e, 0x81, 0x70};
  const auto it = std::search(p.begin(), p.end(), needle.begin(), needle.end());
  ASSERT_NE(it, p.end());
  EXPECT_EQ(it - p.begin(), 1080);
}

TEST(MsgWire, LowStateTickAndCrcAreWhereACdrReaderFindsThem) {
  // After foot_force[4] and foot_force_est[4] (16 bytes) comes tick (uint32, aligned: 1096), and
  // crc is the last 4 bytes.
  unitree_go_msg_dds__LowState_ s{};
  s.tick = 0xa1b2c3d4u;
  s.crc = 0x01020304u;
  const Bytes p = payload(serialize(unitree_go_msg_dds__LowState__desc, &s));
  ASSERT_EQ(p.size(), 1176u);
  EXPECT_EQ(p[1096], 0xd4);
  EXPECT_EQ(p[1099], 0xa1);
  EXPECT_EQ(p[1172], 0x04);
  EXPECT_EQ(p[1175], 0x01);
}

TEST(MsgWire, NestedTypeSizes) {
  // Hand-derived XCDR1 sizes (alignment = primitive size, relative to the payload start):
  // TimeSpec_ 4+4; IMUState_ 13 floats + 1 octet; PathPoint_ 7 floats;
  // MotorState_ 1 (+3 pad) + 7*4 + 1 (+3 pad) + 4 + 2*4 = 48; BmsState_ 4*1 + 4 + 2 + 2 + 2 + 15*2 = 44.
  unitree_go_msg_dds__TimeSpec_ t{};
  EXPECT_EQ(payload(serialize(unitree_go_msg_dds__TimeSpec__desc, &t)).size(), 8u);
  unitree_go_msg_dds__IMUState_ imu{};
  EXPECT_EQ(payload(serialize(unitree_go_msg_dds__IMUState__desc, &imu)).size(), 53u);
  unitree_go_msg_dds__PathPoint_ pp{};
  EXPECT_EQ(payload(serialize(unitree_go_msg_dds__PathPoint__desc, &pp)).size(), 28u);
  unitree_go_msg_dds__MotorState_ m{};
  EXPECT_EQ(payload(serialize(unitree_go_msg_dds__MotorState__desc, &m)).size(), 48u);
  unitree_go_msg_dds__BmsState_ b{};
  EXPECT_EQ(payload(serialize(unitree_go_msg_dds__BmsState__desc, &b)).size(), 44u);
}

TEST(MsgWire, PointStampedLayout) {
  // Time_ 8; frame_id "odom": length 4 + 5 bytes (with NUL) -> 17, pad to 24 for the doubles; 3 doubles.
  geometry_msgs_msg_dds__PointStamped_ s{};
  char frame[] = "odom";
  s.header.frame_id = frame;
  s.point.x = 1.5;
  const Bytes p = payload(serialize(geometry_msgs_msg_dds__PointStamped__desc, &s));
  ASSERT_EQ(p.size(), 48u);
  EXPECT_EQ(p[8], 5);  // string length including the NUL
  EXPECT_EQ(std::memcmp(&p[12], "odom", 5), 0);
  double x;
  std::memcpy(&x, &p[24], 8);
  EXPECT_EQ(x, 1.5);
}

TEST(MsgWire, RequestAndResponseLayout) {
  // Request_: identity 16 + lease 8 + policy (int32 + boolean -> 5, pad to 8) = 32; parameter
  // "{}": 4 + 3 -> 39, pad 1 -> 40; binary: length 4 + 2 octets = 46.
  unitree_api_msg_dds__Request_ r{};
  char param[] = "{}";
  std::uint8_t bin[2] = {0xff, 0xd8};
  r.header.identity.id = 0x1122334455667788LL;
  r.header.identity.api_id = 1008;
  r.header.policy.noreply = true;
  r.parameter = param;
  r.binary._buffer = bin;
  r.binary._length = r.binary._maximum = 2;
  const Bytes p = payload(serialize(unitree_api_msg_dds__Request__desc, &r));
  ASSERT_EQ(p.size(), 46u);
  EXPECT_EQ(p[0], 0x88);
  EXPECT_EQ(p[8], 0xf0);  // 1008 = 0x03f0
  EXPECT_EQ(p[9], 0x03);
  EXPECT_EQ(p[28], 1);  // noreply
  EXPECT_EQ(p[44], 0xff);
  // Response_: identity 16 + status 4 = 20; data "": 4 + 1 -> 25, pad 3 -> 28; binary empty: 4 = 32.
  unitree_api_msg_dds__Response_ resp{};
  char empty[] = "";
  resp.data = empty;
  EXPECT_EQ(payload(serialize(unitree_api_msg_dds__Response__desc, &resp)).size(), 32u);
}

TEST(MsgWire, RegisteredTypeNames) {
  EXPECT_STREQ(unitree_go_msg_dds__SportModeState__desc.m_typename, "unitree_go::msg::dds_::SportModeState_");
  EXPECT_STREQ(unitree_go_msg_dds__LowState__desc.m_typename, "unitree_go::msg::dds_::LowState_");
  EXPECT_STREQ(unitree_go_msg_dds__IMUState__desc.m_typename, "unitree_go::msg::dds_::IMUState_");
  EXPECT_STREQ(unitree_go_msg_dds__MotorState__desc.m_typename, "unitree_go::msg::dds_::MotorState_");
  EXPECT_STREQ(unitree_go_msg_dds__BmsState__desc.m_typename, "unitree_go::msg::dds_::BmsState_");
  EXPECT_STREQ(unitree_go_msg_dds__TimeSpec__desc.m_typename, "unitree_go::msg::dds_::TimeSpec_");
  EXPECT_STREQ(unitree_go_msg_dds__PathPoint__desc.m_typename, "unitree_go::msg::dds_::PathPoint_");
  EXPECT_STREQ(unitree_api_msg_dds__Request__desc.m_typename, "unitree_api::msg::dds_::Request_");
  EXPECT_STREQ(unitree_api_msg_dds__Response__desc.m_typename, "unitree_api::msg::dds_::Response_");
  EXPECT_STREQ(unitree_api_msg_dds__RequestHeader__desc.m_typename, "unitree_api::msg::dds_::RequestHeader_");
  EXPECT_STREQ(geometry_msgs_msg_dds__PointStamped__desc.m_typename,
               "geometry_msgs::msg::dds_::PointStamped_");
  EXPECT_STREQ(geometry_msgs_msg_dds__Point__desc.m_typename, "geometry_msgs::msg::dds_::Point_");
  EXPECT_STREQ(std_msgs_msg_dds__Header__desc.m_typename, "std_msgs::msg::dds_::Header_");
  EXPECT_STREQ(builtin_interfaces_msg_dds__Time__desc.m_typename, "builtin_interfaces::msg::dds_::Time_");
}

TEST(MsgWire, KeylessAndFinalWithTypeInformation) {
  const dds_topic_descriptor_t* all[] = {
      &unitree_go_msg_dds__SportModeState__desc, &unitree_go_msg_dds__LowState__desc,
      &unitree_api_msg_dds__Request__desc, &unitree_api_msg_dds__Response__desc,
      &geometry_msgs_msg_dds__PointStamped__desc};
  for (const auto* d : all) {
    EXPECT_EQ(d->m_nkeys, 0u) << d->m_typename;
    ASSERT_GT(d->type_information.sz, 0u) << d->m_typename;
    ASSERT_GT(d->type_mapping.sz, 0u) << d->m_typename;
    // Complete type object of a final struct: EK_COMPLETE 0xf2, TK_STRUCTURE 0x51, flags IS_FINAL (LE).
    EXPECT_TRUE(contains(d->type_mapping, {0xf2, 0x51, 0x01, 0x00})) << d->m_typename;
    EXPECT_FALSE(contains(d->type_mapping, {0xf2, 0x51, 0x02, 0x00})) << d->m_typename << " appendable";
    EXPECT_FALSE(contains(d->type_mapping, {0xf2, 0x51, 0x04, 0x00})) << d->m_typename << " mutable";
  }
}

// Type identifiers (EK + 14-byte hash) copied from unitree_sdk2's generated headers
// (include/unitree/idl/go2/SportModeState_.hpp, LowState_.hpp type_map_blob/type_info_blob;
// include/unitree/idl/ros2/PointStamped_.hpp type_info_blob). Equal hashes = identical type objects.
TEST(MsgWire, TypeIdentifiersEqualUnitreeSdk2) {
  const Bytes smstate_minimal{0xf1, 0x9f, 0xa6, 0xcc, 0xdc, 0x5c, 0xaf, 0xde,
                              0xaa, 0xb8, 0xa7, 0x62, 0xe3, 0x10, 0x44};
  const Bytes smstate_complete{0xf2, 0xe5, 0x97, 0x49, 0x63, 0x0f, 0xff, 0x75,
                               0xcc, 0x17, 0x0a, 0xfb, 0x23, 0x87, 0x83};
  const Bytes lowstate_complete{0xf2, 0x08, 0xf2, 0x39, 0xc4, 0x71, 0xd3, 0xa2,
                                0x7e, 0x67, 0xe7, 0xc7, 0x72, 0x31, 0x84};
  const Bytes imu_complete{0xf2, 0xc4, 0xec, 0xb4, 0x9c, 0xd7, 0xb2, 0x25,
                           0xd2, 0x26, 0x28, 0xb6, 0xb7, 0x64, 0xcc};
  EXPECT_TRUE(contains(unitree_go_msg_dds__SportModeState__desc.type_information, smstate_minimal));
  EXPECT_TRUE(contains(unitree_go_msg_dds__SportModeState__desc.type_information, smstate_complete));
  EXPECT_TRUE(contains(unitree_go_msg_dds__LowState__desc.type_information, lowstate_complete));
  EXPECT_TRUE(contains(unitree_go_msg_dds__LowState__desc.type_information, imu_complete));
  EXPECT_EQ(unitree_go_msg_dds__SportModeState__desc.type_mapping.sz, 2316u);  // SDK2 type_map_blob_sz
  EXPECT_EQ(unitree_go_msg_dds__SportModeState__desc.type_information.sz, 244u);

  // Request_/Response_ (include/unitree/robot/internal/internal_idl_decl/*.hpp type_info_blob).
  const Bytes request_minimal{0xf1, 0xcb, 0xa4, 0xdc, 0x96, 0x5d, 0x39, 0x3a,
                              0xda, 0x76, 0xb4, 0xde, 0x08, 0x19, 0x25};
  const Bytes request_complete{0xf2, 0xc4, 0x7a, 0x44, 0x29, 0xfc, 0xbf, 0x53,
                               0x94, 0x86, 0x49, 0x87, 0x53, 0xc4, 0x8f};
  const Bytes response_minimal{0xf1, 0x48, 0xc9, 0x97, 0xd3, 0x79, 0xc3, 0xe1,
                               0x8c, 0x53, 0x0b, 0x5f, 0x8f, 0xe9, 0x46};
  const Bytes response_complete{0xf2, 0xd1, 0xc3, 0x2c, 0xc0, 0x22, 0x14, 0x90,
                                0x1a, 0x46, 0x4a, 0x6c, 0x51, 0x32, 0x5d};
  EXPECT_TRUE(contains(unitree_api_msg_dds__Request__desc.type_information, request_minimal));
  EXPECT_TRUE(contains(unitree_api_msg_dds__Request__desc.type_information, request_complete));
  EXPECT_TRUE(contains(unitree_api_msg_dds__Response__desc.type_information, response_minimal));
  EXPECT_TRUE(contains(unitree_api_msg_dds__Response__desc.type_information, response_complete));
  EXPECT_EQ(unitree_api_msg_dds__Request__desc.type_information.sz, 292u);  // SDK2 type_info_blob_sz
  EXPECT_EQ(unitree_api_msg_dds__Response__desc.type_mapping.sz, 1068u);    // SDK2 type_map_blob_sz

  // PointStamped_: the whole TypeInformation blob.
  const Bytes point_stamped_info{
      0xf0, 0x00, 0x00, 0x00, 0x01, 0x10, 0x00, 0x40, 0x70, 0x00, 0x00, 0x00, 0x6c, 0x00, 0x00, 0x00, 0x14,
      0x00, 0x00, 0x00, 0xf1, 0xbc, 0x24, 0xf4, 0xb3, 0xd4, 0xb8, 0xc5, 0x25, 0x31, 0xec, 0x3b, 0xeb, 0x9c,
      0x24, 0x00, 0x55, 0x00, 0x00, 0x00, 0x03, 0x00, 0x00, 0x00, 0x4c, 0x00, 0x00, 0x00, 0x03, 0x00, 0x00,
      0x00, 0x14, 0x00, 0x00, 0x00, 0xf1, 0xdc, 0xf1, 0x2c, 0xd2, 0xdd, 0x5e, 0x71, 0x2c, 0xb7, 0xb1, 0xe5,
      0x1f, 0xa3, 0xf2, 0x00, 0x48, 0x00, 0x00, 0x00, 0x14, 0x00, 0x00, 0x00, 0xf1, 0x56, 0x7c, 0x5a, 0x93,
      0x54, 0x1c, 0x3b, 0x10, 0x86, 0xa4, 0xba, 0x46, 0xf9, 0x8d, 0x00, 0x37, 0x00, 0x00, 0x00, 0x14, 0x00,
      0x00, 0x00, 0xf1, 0x5e, 0x73, 0x97, 0xe7, 0xe8, 0x64, 0x40, 0xdf, 0x64, 0xaf, 0x76, 0xcd, 0x4c, 0xbc,
      0x00, 0x47, 0x00, 0x00, 0x00, 0x02, 0x10, 0x00, 0x40, 0x70, 0x00, 0x00, 0x00, 0x6c, 0x00, 0x00, 0x00,
      0x14, 0x00, 0x00, 0x00, 0xf2, 0x48, 0xc5, 0xdf, 0xc4, 0x35, 0xf9, 0x84, 0x49, 0xf9, 0x9e, 0x53, 0x04,
      0x09, 0xd0, 0x00, 0x98, 0x00, 0x00, 0x00, 0x03, 0x00, 0x00, 0x00, 0x4c, 0x00, 0x00, 0x00, 0x03, 0x00,
      0x00, 0x00, 0x14, 0x00, 0x00, 0x00, 0xf2, 0xe5, 0x76, 0x5e, 0xc4, 0x8c, 0xff, 0xd4, 0x19, 0xed, 0x7f,
      0xe8, 0x4e, 0x2a, 0x55, 0x00, 0x7f, 0x00, 0x00, 0x00, 0x14, 0x00, 0x00, 0x00, 0xf2, 0xd4, 0x85, 0x4f,
      0x13, 0xae, 0xf3, 0x2d, 0xfe, 0x21, 0x57, 0xf3, 0xe6, 0x32, 0x0d, 0x00, 0x76, 0x00, 0x00, 0x00, 0x14,
      0x00, 0x00, 0x00, 0xf2, 0x04, 0xac, 0x28, 0xf9, 0x19, 0x64, 0x23, 0x5d, 0xc9, 0x81, 0xe3, 0xf8, 0xfa,
      0xdf, 0x00, 0x7c, 0x00, 0x00, 0x00};
  const auto& ti = geometry_msgs_msg_dds__PointStamped__desc.type_information;
  ASSERT_EQ(ti.sz, point_stamped_info.size());
  EXPECT_TRUE(std::equal(point_stamped_info.begin(), point_stamped_info.end(), ti.data));
}
