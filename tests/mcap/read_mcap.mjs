// The peer reader of the MCAP export tests: reads a file with Foxglove's @mcap/core, validating every
// CRC it carries, and prints what it found as one JSON object for the C++ test to compare with the store.
// usage: node read_mcap.mjs FILE.mcap   (run from the folder where `npm install @mcap/core@2` put node_modules)
// Exits 1 with "INVALID: <reason>" on stderr when the reader rejects the file.
import { McapStreamReader, McapIndexedReader } from "@mcap/core";
import { crc32 } from "@foxglove/crc";
import { createHash } from "node:crypto";
import { readFileSync } from "node:fs";

const buf = readFileSync(process.argv[2]);
const big = (v) => v.toString();
try {
  // 1) Linear pass over every record with chunk CRCs checked; also collects the Metadata records.
  const stream = new McapStreamReader({ validateCrcs: true });
  stream.append(buf);
  const linearCounts = new Map();
  const metadata = [];
  let streamedRecords = 0;
  for (let r; (r = stream.nextRecord()); ) {
    ++streamedRecords;
    if (r.type === "Message") linearCounts.set(r.channelId, (linearCounts.get(r.channelId) ?? 0) + 1);
    if (r.type === "Metadata") metadata.push({ name: r.name, metadata: Object.fromEntries(r.metadata) });
  }
  if (!stream.done()) throw new Error("truncated: no Footer and closing magic");

  // 2) Indexed pass: Footer, summary CRC (checked by Initialize), chunk and message indexes, chunk CRCs.
  const readable = { size: async () => BigInt(buf.length),
    read: async (off, len) => buf.subarray(Number(off), Number(off + len)) };
  const reader = await McapIndexedReader.Initialize({ readable });
  // The data-section CRC is exposed, not checked, by @mcap/core: check it here with its own crc32.
  const dataCrc = reader.dataSectionCrc;
  const computed = crc32(buf.subarray(0, Number(reader.dataEndOffset)));
  if (dataCrc === undefined) throw new Error("the Data End record carries no data section CRC");
  if (dataCrc !== computed) throw new Error(`data section CRC ${dataCrc} != computed ${computed}`);
  const footerSummaryCrc = buf.readUInt32LE(buf.length - 8 - 4);
  if (footerSummaryCrc === 0) throw new Error("the Footer carries no summary CRC");

  const channels = new Map();
  for (const [id, ch] of reader.channelsById) {
    const schema = reader.schemasById.get(ch.schemaId);
    channels.set(id, {
      id, topic: ch.topic, message_encoding: ch.messageEncoding, metadata: Object.fromEntries(ch.metadata),
      schema_name: schema?.name ?? null, schema_encoding: schema?.encoding ?? null,
      schema: schema ? JSON.parse(new TextDecoder().decode(schema.data)) : null,
      count: 0, first_log_time: null, last_log_time: null, publish_equals_log: true,
      log_time_sorted: true, linear_count: linearCounts.get(id) ?? 0, messages: [],
    });
  }
  for await (const m of reader.readMessages({ validateCrcs: true })) {
    const c = channels.get(m.channelId);
    if (!c) throw new Error(`message on channel ${m.channelId}, which the summary does not list`);
    const text = new TextDecoder("utf-8", { fatal: true }).decode(m.data);
    const value = JSON.parse(text);
    if (c.last_log_time !== null && m.logTime < BigInt(c.last_log_time)) c.log_time_sorted = false;
    if (c.first_log_time === null) c.first_log_time = big(m.logTime);
    c.last_log_time = big(m.logTime);
    if (m.publishTime !== m.logTime) c.publish_equals_log = false;
    if (typeof value.data === "string") {
      // Images: report the decoded bytes' length and SHA-256 instead of the base64 text.
      const bytes = Buffer.from(value.data, "base64");
      value.data = { bytes: bytes.length, sha256: createHash("sha256").update(bytes).digest("hex") };
    }
    c.messages.push({ log_time: big(m.logTime), sequence: m.sequence, value });
    ++c.count;
  }
  const metadataIndexed = [];
  for await (const m of reader.readMetadata()) metadataIndexed.push(m.name);
  const s = reader.statistics;
  const out = {
    header: { profile: reader.header.profile, library: reader.header.library },
    chunks: reader.chunkIndexes.length,
    streamed_records: streamedRecords,
    statistics: s ? {
      message_count: big(s.messageCount), schema_count: s.schemaCount, channel_count: s.channelCount,
      metadata_count: s.metadataCount, chunk_count: s.chunkCount,
      message_start_time: big(s.messageStartTime), message_end_time: big(s.messageEndTime),
      channel_message_counts: Object.fromEntries([...s.channelMessageCounts].map(([k, v]) => [k, big(v)])),
    } : null,
    channels: [...channels.values()],
    metadata,
    metadata_indexed: metadataIndexed,
  };
  process.stdout.write(JSON.stringify(out));
} catch (e) {
  console.error("INVALID:", e.message);
  process.exit(1);
}
