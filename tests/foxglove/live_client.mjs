// A client of `subtask view` as Foxglove is one: Foxglove's WebSocket protocol client
// (@foxglove/ws-protocol) subscribes to every channel it advertises and decodes every message
// with Foxglove's OMG IDL deserializer (CDR channels) or JSON.parse; on the server's close it
// writes what it got as JSON (per topic: count and the decoded messages of joint_state, the link
// frames' count, the robot description, the Time frames). `count` only counts each topic's
// messages (the server's cost without the decoding's); `hostile` sends what a server must
// refuse and reports its answers. (A stalled client is a normal one stopped with SIGSTOP.)
//   usage: node live_client.mjs URL OUT.json [normal|count|hostile]
//   (touches OUT.json.ready once subscribed)
import wsProtocol from "@foxglove/ws-protocol"; // CommonJS: no named exports
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import WebSocket from "ws";
import fs from "node:fs";

const { FoxgloveClient } = wsProtocol;
const [url, out, mode = "normal"] = process.argv.slice(2);
const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
const client = new FoxgloveClient({ ws });
const channels = new Map(); // subscription id -> { channel, decode }
const got = { serverInfo: null, topics: {}, states: [], frames: 0, robot: null, times: 0, statuses: [], close: null };
let lastFrames = null;

client.on("serverInfo", (info) => (got.serverInfo = info));
client.on("status", (s) => got.statuses.push(s));
client.on("advertise", (advertised) => {
  for (const channel of advertised) {
    let decode;
    if (channel.encoding === "cdr" && channel.schemaEncoding === "omgidl") {
      const reader = new MessageReader(channel.schemaName, parseIDL(channel.schema));
      decode = (view) => reader.readMessage(new Uint8Array(view.buffer, view.byteOffset, view.byteLength));
    } else if (channel.encoding === "json") {
      decode = (view) => JSON.parse(new TextDecoder().decode(view));
    } else {
      throw new Error(`${channel.topic}: encoding ${channel.encoding} / ${channel.schemaEncoding}`);
    }
    channels.set(client.subscribe(channel.id), { channel, decode });
    got.topics[channel.topic] = 0;
  }
  fs.writeFileSync(`${out}.ready`, "");
  if (mode === "hostile") {
    ws.send("{not json");
    ws.send(JSON.stringify({ op: "setParameters", parameters: [] }));
    ws.send(JSON.stringify({ op: "subscribe", subscriptions: [{ id: 0, channelId: 424242 }] }));
    ws.send("[".repeat(1000)); // nested deeper than the server reads
    ws.send(Buffer.from([1, 2, 3]));
    setTimeout(() => ws.send("x".repeat(1 << 20)), 500); // over the server's message limit: it closes
  }
});
client.on("message", ({ subscriptionId, timestamp, data }) => {
  const { channel, decode } = channels.get(subscriptionId);
  got.topics[channel.topic]++;
  if (mode === "count") return;
  const message = decode(data);
  if (channel.topic.endsWith("joint_state")) {
    got.states.push({ topic: channel.topic, k: Number(message.k), t: message.t, q: Array.from(message.q),
                      time_ns: timestamp.toString() });
  } else if (channel.topic.endsWith("frame_transforms")) {
    got.frames++;
    lastFrames = message;
  } else if (channel.topic.endsWith("robot_description")) {
    got.robot = message.data;
  }
});
client.on("time", () => got.times++);
client.on("error", (e) => got.statuses.push({ level: 3, message: String(e) }));
client.on("close", (event) => {
  got.close = { code: event.code, reason: String(event.reason ?? "") };
  got.lastFrames = lastFrames ? lastFrames.transforms.map((t) => [t.parent_frame_id, t.child_frame_id]) : null;
  fs.writeFileSync(out, JSON.stringify(got));
  process.exit(0);
});
