// The live run: a Foxglove WebSocket client (@foxglove/ws-protocol) of the server that served
// this page, subscribed to the channels the page draws, each message decoded from its
// advertised schema (OMG IDL in CDR, or JSON).
import { FoxgloveClient } from "@foxglove/ws-protocol";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";

export function decoderOf(encoding, schemaEncoding, schemaName, schema) {
  if (encoding === "cdr" && schemaEncoding === "omgidl") {
    const reader = new MessageReader(schemaName, parseIDL(schema));
    return (bytes) => reader.readMessage(bytes);
  }
  if (encoding === "json") return (bytes) => JSON.parse(new TextDecoder().decode(bytes));
  return null;
}

// A channel's session: its topic up to the last "/" ("subtask/run-42/"), so a view of several
// sessions offers each; the page shows one at a time.
const sessionOf = (topic) => topic.slice(0, topic.lastIndexOf("/") + 1);

// Calls on.message(topic without its session prefix, decoded message), on.state(text) and
// on.sessions(the sessions offered, the one shown). Shows the first session offered until
// choose() picks another. Returns { close(), choose(session), subscribed(): the number of
// channels subscribed }.
export function connectLive(url, wanted, on) {
  const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  const client = new FoxgloveClient({ ws });
  const offered = new Map(); // session -> its channels the page draws
  const subscribed = new Map(); // subscription id -> { topic, decode }
  let shown = null;
  const choose = (session) => {
    for (const id of subscribed.keys()) client.unsubscribe(id);
    subscribed.clear();
    shown = session;
    for (const channel of offered.get(session) ?? []) {
      const decode = decoderOf(channel.encoding, channel.schemaEncoding, channel.schemaName, channel.schema);
      if (decode) subscribed.set(client.subscribe(channel.id), { topic: channel.topic.split("/").pop(), decode });
    }
    on.sessions([...offered.keys()], shown);
  };
  client.on("open", () => on.state("connected"));
  client.on("serverInfo", (info) => on.state(`live: ${info.name}`));
  client.on("advertise", (channels) => {
    for (const channel of channels) {
      if (!wanted.has(channel.topic.split("/").pop())) continue;
      const session = sessionOf(channel.topic);
      if (!offered.has(session)) offered.set(session, []);
      offered.get(session).push(channel);
    }
    if (shown === null && offered.size) choose(offered.keys().next().value);
    else on.sessions([...offered.keys()], shown);
  });
  client.on("message", ({ subscriptionId, data }) => {
    const channel = subscribed.get(subscriptionId);
    if (!channel) return;
    on.message(channel.topic, channel.decode(new Uint8Array(data.buffer, data.byteOffset, data.byteLength)));
  });
  client.on("close", () => on.state("live: the server closed the connection"));
  client.on("error", () => on.state("live: no server (open a recording)"));
  return { close: () => client.close(), choose, subscribed: () => subscribed.size };
}
