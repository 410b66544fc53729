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

// Calls onMessage(topic without its session prefix, decoded message) and onState(text).
// Returns { close(), subscribed(): the number of channels subscribed }.
export function connectLive(url, wanted, onMessage, onState) {
  const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  const client = new FoxgloveClient({ ws });
  const subscribed = new Map(); // subscription id -> { topic, decode }
  client.on("open", () => onState("connected"));
  client.on("serverInfo", (info) => onState(`live: ${info.name}`));
  client.on("advertise", (channels) => {
    for (const channel of channels) {
      const topic = channel.topic.split("/").pop();
      if (!wanted.has(topic)) continue;
      const decode = decoderOf(channel.encoding, channel.schemaEncoding, channel.schemaName, channel.schema);
      if (decode) subscribed.set(client.subscribe(channel.id), { topic, decode });
    }
  });
  client.on("message", ({ subscriptionId, data }) => {
    const channel = subscribed.get(subscriptionId);
    if (!channel) return;
    onMessage(channel.topic, channel.decode(new Uint8Array(data.buffer, data.byteOffset, data.byteLength)));
  });
  client.on("close", () => onState("live: the server closed the connection"));
  client.on("error", () => onState("live: no server (open a recording)"));
  return { close: () => client.close(), subscribed: () => subscribed.size };
}
