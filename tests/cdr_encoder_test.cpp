// The CDR encoder against Fast DDS's generated serializers: for a sample of every topic type,
// decode(Fast DDS's bytes) re-encodes to the same bytes, and values that do not fit are refused.
#include "subtask/recording/cdr_encoder.hpp"

#include <gtest/gtest.h>

#include "subtask/msg/subtaskPubSubTypes.h"
#include "subtask_idl_text.hpp"

namespace subtask::recording {
namespace {

const IdlStruct& type_of(const std::string& name) {
  static const auto types = parse_idl(msg::kIdlText);
  return types.at(name);
}

template <typename PubSub, typename Msg>
std::vector<std::uint8_t> fast_dds_bytes(Msg& m) {
  PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  EXPECT_TRUE(type.serialize(&m, &payload));
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

template <typename PubSub, typename Msg>
void expect_round_trip(Msg m) {
  const std::vector<std::uint8_t> bytes = fast_dds_bytes<PubSub>(m);
  const IdlStruct& type = type_of(PubSub().getName());
  EXPECT_EQ(encode_cdr(type, decode_cdr(type, bytes)), bytes) << type.name;
}

TEST(CdrEncoder, GivesFastDdsBytesForEveryTopicType) {
  msg::JointState s;
  s.k(123456789012LL);
  s.t(1.5);
  s.last(true);
  s.q({0.1, -0.2, 0.3, 1e-300, -0.0, 7.0, 2.5});
  s.qd({1.0, 2.0, 3.0});
  expect_round_trip<msg::JointStatePubSubType>(s);

  msg::ControllerStatus c;  // strings, doubles and booleans between sequences: every alignment
  c.k(3);
  c.subtask("min_motion");
  c.e({1e-4, 2e-4, 3e-4});
  c.eN_dot({0.5, 0.25});
  c.damped(true);
  c.compute_us(1.25);
  c.command_id(-1);
  expect_round_trip<msg::ControllerStatusPubSubType>(c);

  msg::PlantStatus p;
  p.clamped(true);
  p.message("integration diverged");
  p.clamped_steps(18446744073709551615ULL);
  p.jitter_us(3.0);
  expect_round_trip<msg::PlantStatusPubSubType>(p);

  msg::NodeAnnounce a;
  a.role("trajectory");
  a.node("trajectory_node[1@h]");
  a.joint_names({"a", "bc", "def"});
  a.dt(1e-3);
  a.recorders(2);
  expect_round_trip<msg::NodeAnnouncePubSubType>(a);

  msg::RunStart r;
  r.go(true);
  r.accepted({"x", "yz"});
  expect_round_trip<msg::RunStartPubSubType>(r);

  msg::ControllerCommand cmd;
  cmd.id(9);
  cmd.apply_at_k(-1);
  cmd.subtask("none");
  cmd.kp(-1.0);
  expect_round_trip<msg::ControllerCommandPubSubType>(cmd);

  expect_round_trip<msg::TaskSetpointPubSubType>(msg::TaskSetpoint());
  expect_round_trip<msg::JointTorquePubSubType>(msg::JointTorque());
}

TEST(CdrEncoder, RefusesWhatDoesNotFitTheType) {
  const IdlStruct& state = type_of("subtask::msg::JointState");
  const auto values = [](std::vector<double> q) {
    return std::vector<IdlValue>{std::int64_t{0}, 0.0, false, std::move(q), std::vector<double>()};
  };
  EXPECT_NO_THROW(encode_cdr(state, values(std::vector<double>(16, 0.0))));
  try {
    encode_cdr(state, values(std::vector<double>(17, 0.0)));
    FAIL() << "a sequence past its bound was encoded";
  } catch (const EncodeError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'q': a sequence of 17 exceeds its bound 16"), std::string::npos) << e.what();
  }
  std::vector<IdlValue> wrong_kind = values({});
  wrong_kind[0] = 1.0;  // k is an integer
  EXPECT_THROW(encode_cdr(state, wrong_kind), EncodeError);
  EXPECT_THROW(encode_cdr(state, {std::int64_t{0}}), EncodeError);  // too few values

  const IdlStruct& announce = type_of("subtask::msg::NodeAnnounce");
  std::vector<IdlValue> a;
  for (const IdlField& f : announce.fields) {
    if (f.kind == IdlField::Kind::string) a.emplace_back(std::string());
    if (f.kind == IdlField::Kind::string_sequence) a.emplace_back(std::vector<std::string>{std::string(65, 'j')});
    if (f.kind == IdlField::Kind::float64) a.emplace_back(0.0);
    if (f.kind == IdlField::Kind::int32) a.emplace_back(std::int64_t{1} << 40);
  }
  EXPECT_THROW(encode_cdr(announce, a), EncodeError);  // a joint name past 64, and recorders past int32
}

}  // namespace
}  // namespace subtask::recording
