// A recording for replay: the MCAP file read with the reference library (@mcap/core) through
// its summary's indexes, each message decoded from its channel's schema, the URDF from the
// robot.urdf attachment (docs/recording.md).
import { McapIndexedReader } from "@mcap/core";
import { decoderOf } from "./live_source.js";

// Calls onRobot(the URDF's text), then onMessage(topic without its session prefix, decoded
// message) for every message of a `wanted` topic in log time order. Throws an Error naming what
// is wrong with the file.
export async function readRecording(bytes, wanted, onRobot, onMessage) {
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
  };
  const reader = await McapIndexedReader.Initialize({ readable });
  let urdf = null;
  for await (const a of reader.readAttachments({ name: "robot.urdf" })) urdf = new TextDecoder().decode(a.data);
  if (urdf === null) throw new Error("the recording has no robot.urdf attachment");
  onRobot(urdf);
  const decoders = new Map(); // channel id -> { topic, decode }
  for (const [id, channel] of reader.channelsById) {
    const topic = channel.topic.split("/").pop();
    const schema = reader.schemasById.get(channel.schemaId);
    if (!wanted.has(topic) || !schema) continue;
    const decode = decoderOf(channel.messageEncoding, schema.encoding, schema.name, new TextDecoder().decode(schema.data));
    if (decode) decoders.set(id, { topic, decode });
  }
  const topics = [...reader.channelsById.values()].filter((c) => decoders.has(c.id)).map((c) => c.topic);
  for await (const m of reader.readMessages({ topics })) {
    const d = decoders.get(m.channelId);
    onMessage(d.topic, d.decode(m.data));
  }
}
