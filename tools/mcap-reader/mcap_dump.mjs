#!/usr/bin/env node
// mcap_dump: an MCAP file read by the MCAP project's own reader (@mcap/core) and every message
// decoded by its channel's schema (@foxglove/rosmsg parses ros2msg text, @foxglove/rosmsg2-serialization
// decodes CDR), printed as one JSON document. An independent check of a writer: CRCs, indexes,
// summary offsets and statistics are verified, and any fault is an error (exit 2).
//
//   node mcap_dump.mjs [--stream] [--summary-only] [--topic TOPIC]... FILE
//
// Default: McapIndexedReader (footer -> summary -> chunk indexes -> message indexes -> chunks),
// plus checks the library leaves to its user: the data section CRC, every summary offset group,
// the statistics against the messages read, and a streaming pass that must find the same
// messages. --stream: McapStreamReader only, front to back, for a file cut short (a crash): it
// recovers the messages of every complete chunk and reports where it stopped.
// README.md (this folder) describes the output.

import { createHash } from "node:crypto";
import { readFileSync } from "node:fs";
import { readFile } from "node:fs/promises";

// The npm modules, installed by tools/install-deps.sh with the lock file's hash beside them:
// missing or stale modules are an error that says so, never a different reader.
{
  const here = new URL(".", import.meta.url);
  const want = createHash("sha256").update(readFileSync(new URL("package-lock.json", here))).digest("hex");
  let have = "";
  try {
    have = readFileSync(new URL("node_modules/.hyperdog-lock.sha256", here), "utf8").trim();
  } catch {}
  if (have !== want) {
    process.stderr.write(
      `mcap_dump: the reader's npm modules (${new URL("node_modules", here).pathname}) are ` +
        `${have ? "older than its package-lock.json" : "not installed"}: run tools/install-deps.sh\n`);
    process.exit(2);
  }
}
const { crc32 } = await import("@foxglove/crc");
const { McapIndexedReader, McapStreamReader } = await import("@mcap/core");
const { parse: parseRosMsg } = await import("@foxglove/rosmsg");
const { MessageReader } = await import("@foxglove/rosmsg2-serialization");
const { decompress: zstdDecompress } = await import("fzstd");

const kUsage = "usage: mcap_dump.mjs [--stream] [--summary-only] [--topic TOPIC]... FILE";
const kOpcodeNames = {
  1: "Header", 2: "Footer", 3: "Schema", 4: "Channel", 5: "Message", 6: "Chunk", 7: "MessageIndex",
  8: "ChunkIndex", 9: "Attachment", 10: "AttachmentIndex", 11: "Statistics", 12: "Metadata",
  13: "MetadataIndex", 14: "SummaryOffset", 15: "DataEnd",
};
// ROS 2's middleware pads a CDR message to a multiple of 4 bytes: up to 3 bytes may follow the
// last field; more means the schema does not describe the bytes.
const kMaxCdrPaddingBytes = 3;

const decompressHandlers = {
  zstd: (buffer, size) => {
    const out = zstdDecompress(buffer, new Uint8Array(Number(size)));
    if (out.byteLength !== Number(size))
      throw new Error(`zstd chunk decompressed to ${out.byteLength} bytes, its uncompressed_size says ${size}`);
    return out;
  },
};

class DumpError extends Error {}

// JSON with BigInt as exact integers, typed arrays as arrays, Maps as objects, and the
// non-finite floats CDR can hold as the strings "NaN", "Infinity", "-Infinity".
function toJson(value, indent = "") {
  const next = indent + "  ";
  if (value === null || value === undefined) return "null";
  if (typeof value === "bigint") return value.toString();
  if (typeof value === "number") return Number.isFinite(value) ? String(value) : JSON.stringify(String(value));
  if (typeof value === "string" || typeof value === "boolean") return JSON.stringify(value);
  if (ArrayBuffer.isView(value)) value = Array.from(value);
  if (value instanceof Map) value = Object.fromEntries([...value.entries()].map(([k, v]) => [String(k), v]));
  if (Array.isArray(value)) {
    if (value.length === 0) return "[]";
    // Arrays of numbers on one line: a message's arrays stay readable.
    if (value.every((v) => typeof v === "number" || typeof v === "bigint"))
      return "[" + value.map((v) => toJson(v)).join(", ") + "]";
    return "[\n" + value.map((v) => next + toJson(v, next)).join(",\n") + "\n" + indent + "]";
  }
  const keys = Object.keys(value);
  if (keys.length === 0) return "{}";
  return "{\n" + keys.map((k) => next + JSON.stringify(k) + ": " + toJson(value[k], next)).join(",\n") + "\n" + indent + "}";
}

// One decoder per schema; a message's fields as plain values.
class Decoders {
  #schemas;
  #readers = new Map();
  constructor(schemasById) {
    this.#schemas = schemasById;
  }
  decode(channel, message, index) {
    const where = `message ${index} (channel ${channel.id} ${channel.topic}, sequence ${message.sequence}, log time ${message.logTime})`;
    if (channel.messageEncoding === "json") return JSON.parse(new TextDecoder().decode(message.data));
    const schema = this.#schemas.get(channel.schemaId);
    if (channel.messageEncoding !== "cdr" || !schema || schema.encoding !== "ros2msg")
      return { undecoded_bytes: Array.from(message.data) };
    let reader = this.#readers.get(schema.id);
    if (!reader) {
      try {
        reader = new MessageReader(parseRosMsg(new TextDecoder().decode(schema.data), { ros2: true }));
      } catch (e) {
        throw new DumpError(`schema ${schema.id} (${schema.name}): cannot parse its ros2msg text: ${e.message}`);
      }
      this.#readers.set(schema.id, reader);
    }
    let fields;
    try {
      fields = reader.readMessage(message.data);
    } catch (e) {
      throw new DumpError(`${where}: CDR does not decode with schema ${schema.name}: ${e.message}`);
    }
    const trailing = message.data.byteLength - reader.lastReadByteLength();
    if (trailing > kMaxCdrPaddingBytes)
      throw new DumpError(`${where}: ${trailing} bytes left after decoding with schema ${schema.name}`);
    return fields;
  }
}

// The messages (on TOPICS only, when given) with their decoded fields; every message's index in
// the file's reading order names it in an error.
function decodeAll(messages, channelsById, decoders, topics) {
  const known = new Set([...channelsById.values()].map((c) => c.topic));
  for (const t of topics ?? []) if (!known.has(t)) throw new DumpError(`--topic ${t}: no channel on that topic`);
  const out = [];
  messages.forEach((m, i) => {
    const channel = channelsById.get(m.channelId);
    if (!topics || topics.has(channel.topic)) out.push(messageJson(channel, m, decoders.decode(channel, m, i)));
  });
  return out;
}

function schemaJson(s) {
  return { id: s.id, name: s.name, encoding: s.encoding, data: new TextDecoder().decode(s.data) };
}
function channelJson(c) {
  return { id: c.id, topic: c.topic, schema_id: c.schemaId, message_encoding: c.messageEncoding, metadata: c.metadata };
}
function statisticsJson(s) {
  if (!s) return null;
  return {
    message_count: s.messageCount, schema_count: s.schemaCount, channel_count: s.channelCount,
    attachment_count: s.attachmentCount, metadata_count: s.metadataCount, chunk_count: s.chunkCount,
    message_start_time: s.messageStartTime, message_end_time: s.messageEndTime,
    channel_message_counts: s.channelMessageCounts,
  };
}
function messageJson(channel, m, fields) {
  return {
    topic: channel.topic, channel_id: m.channelId, sequence: m.sequence,
    log_time: m.logTime, publish_time: m.publishTime, size: m.data.byteLength, data: fields,
  };
}

// The whole file front to back through McapStreamReader. Returns what it found and where it
// stopped; a CRC mismatch or a malformed record throws.
function streamRead(bytes, { keepMessages }) {
  const reader = new McapStreamReader({ includeChunks: true, decompressHandlers, validateCrcs: true });
  reader.append(bytes);
  const found = {
    header: null, schemas: new Map(), channels: new Map(), statistics: null, metadata: [],
    messages: [], counts: new Map(), chunks: 0, last_chunk_end: null, data_end: false, footer: null,
  };
  for (let record; (record = reader.nextRecord()); ) {
    switch (record.type) {
      case "Header": found.header = record; break;
      case "Schema": found.schemas.set(record.id, record); break;
      case "Channel": found.channels.set(record.id, record); break;
      case "Chunk": ++found.chunks; break;
      case "Metadata": found.metadata.push(record); break;
      case "Statistics": found.statistics = record; break;
      case "DataEnd": found.data_end = true; break;
      case "Footer": found.footer = record; break;
      case "Message":
        found.counts.set(record.channelId, (found.counts.get(record.channelId) ?? 0n) + 1n);
        if (keepMessages) found.messages.push(record);
        break;
      default: break;
    }
  }
  found.complete = reader.done();
  found.stopped_at_byte = bytes.byteLength - reader.bytesRemaining();
  return found;
}

// Records in [start, end) of BYTES, each {opcode, offset, length}; a record crossing END throws.
function scanRecords(bytes, start, end, what) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const records = [];
  for (let at = start; at < end; ) {
    if (at + 9 > end) throw new DumpError(`${what}: a record prefix at byte ${at} crosses the end at ${end}`);
    const opcode = view.getUint8(at);
    const length = 9 + Number(view.getBigUint64(at + 1, true));
    if (at + length > end) throw new DumpError(`${what}: the ${kOpcodeNames[opcode] ?? opcode} record at byte ${at} (${length} bytes) crosses the end at ${end}`);
    records.push({ opcode, offset: at, length });
    at += length;
  }
  return records;
}

// What McapIndexedReader reads but does not check: the data section CRC, the summary offsets,
// the message indexes' places, the statistics. Throws DumpError on the first fault.
function checkIndexed(bytes, reader, messages, stream) {
  const checks = {};
  // Data section CRC: every byte from the magic up to the DataEnd record.
  const dataEnd = Number(reader.dataEndOffset);
  if (reader.dataSectionCrc !== undefined) {
    const crc = crc32(bytes.subarray(0, dataEnd));
    if (crc !== reader.dataSectionCrc)
      throw new DumpError(`Incorrect data section CRC ${crc} (expected ${reader.dataSectionCrc}, DataEnd at byte ${dataEnd})`);
    checks.data_section_crc = "ok";
  } else {
    checks.data_section_crc = "not written (0)";
  }
  checks.summary_crc = reader.footer.summaryCrc !== 0 ? "ok" : "not written (0)";
  checks.chunk_crcs = "ok";  // the indexed reader validated each while reading its messages

  // Summary offsets: the groups tile the summary from its start to the summary offsets, each
  // holds records of its opcode only; the summary offset section holds SummaryOffset records.
  const summaryStart = Number(reader.footer.summaryStart);
  const offsetStart = Number(reader.footer.summaryOffsetStart);
  const footerAt = bytes.byteLength - 8 - 9 - 20;
  if (offsetStart === 0) {
    checks.summary_offsets = "none";
  } else {
    const offsetRecords = scanRecords(bytes, offsetStart, footerAt, "summary offset section");
    const bad = offsetRecords.find((r) => r.opcode !== 14);
    if (bad) throw new DumpError(`summary offset section: a ${kOpcodeNames[bad.opcode] ?? bad.opcode} record at byte ${bad.offset}`);
    if (offsetRecords.length !== reader.summaryOffsetsByOpcode.size)
      throw new DumpError(`summary offset section: ${offsetRecords.length} records, ${reader.summaryOffsetsByOpcode.size} distinct groups`);
    const groups = [...reader.summaryOffsetsByOpcode.values()].sort((a, b) => (a.groupStart < b.groupStart ? -1 : 1));
    let expectedStart = summaryStart;
    for (const g of groups) {
      const name = kOpcodeNames[g.groupOpcode] ?? g.groupOpcode;
      const start = Number(g.groupStart), end = start + Number(g.groupLength);
      if (start !== expectedStart)
        throw new DumpError(`summary offset of the ${name} group: starts at byte ${start}, the summary's records before it end at ${expectedStart}`);
      const records = scanRecords(bytes, start, end, `${name} group (bytes ${start}..${end})`);
      const wrong = records.find((r) => r.opcode !== g.groupOpcode);
      if (wrong) throw new DumpError(`summary offset of the ${name} group: holds a ${kOpcodeNames[wrong.opcode] ?? wrong.opcode} record at byte ${wrong.offset}`);
      expectedStart = end;
    }
    if (expectedStart !== offsetStart)
      throw new DumpError(`summary offsets: the groups end at byte ${expectedStart}, the summary offset section starts at ${offsetStart}`);
    checks.summary_offsets = "ok";
  }

  // Message indexes: each chunk's offsets name MessageIndex records of their channel (opcode,
  // length, channel id), all inside the message index bytes that follow the chunk.
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  for (const ci of reader.chunkIndexes) {
    const first = Number(ci.chunkStartOffset + ci.chunkLength);
    const end = first + Number(ci.messageIndexLength);
    const records = scanRecords(bytes, first, end, `message indexes of the chunk at byte ${ci.chunkStartOffset}`);
    if (records.some((r) => r.opcode !== 7))
      throw new DumpError(`chunk at byte ${ci.chunkStartOffset}: its message index bytes hold a record other than MessageIndex`);
    for (const [channelId, offset] of ci.messageIndexOffsets) {
      const at = Number(offset);
      const record = records.find((r) => r.offset === at);
      const id = record ? view.getUint16(at + 9, true) : undefined;
      if (!record || id !== channelId)
        throw new DumpError(`chunk at byte ${ci.chunkStartOffset}: its message index offset for channel ${channelId} (byte ${at}) points at ${record ? `the message index of channel ${id}` : "no message index record"}`);
    }
  }
  checks.message_indexes = "ok";

  // Statistics against what was read.
  const s = reader.statistics;
  if (s) {
    const counts = new Map();
    let start, end;
    for (const m of messages) {
      counts.set(m.channelId, (counts.get(m.channelId) ?? 0n) + 1n);
      if (start === undefined || m.logTime < start) start = m.logTime;
      if (end === undefined || m.logTime > end) end = m.logTime;
    }
    const expect = (what, got, want) => {
      if (got !== want) throw new DumpError(`statistics: ${what} is ${got}, the file holds ${want}`);
    };
    expect("message_count", s.messageCount, BigInt(messages.length));
    expect("schema_count", s.schemaCount, reader.schemasById.size);
    expect("channel_count", s.channelCount, reader.channelsById.size);
    expect("chunk_count", s.chunkCount, reader.chunkIndexes.length);
    expect("metadata_count", s.metadataCount, reader.metadataIndexes.length);
    expect("message_start_time", s.messageStartTime, start ?? 0n);
    expect("message_end_time", s.messageEndTime, end ?? 0n);
    for (const [id, n] of counts) expect(`channel_message_counts[${id}]`, s.channelMessageCounts.get(id) ?? 0n, n);
    for (const [id, n] of s.channelMessageCounts) expect(`channel_message_counts[${id}]`, n, counts.get(id) ?? 0n);
    checks.statistics = "ok";
  } else {
    checks.statistics = "none";
  }

  // The streaming pass: the same messages per channel, and a complete file.
  if (!stream.complete) throw new DumpError(`streaming pass: the file ends before its footer (stopped at byte ${stream.stopped_at_byte})`);
  const indexedCounts = new Map();
  for (const m of messages) indexedCounts.set(m.channelId, (indexedCounts.get(m.channelId) ?? 0n) + 1n);
  for (const id of new Set([...stream.counts.keys(), ...indexedCounts.keys()])) {
    const indexed = indexedCounts.get(id) ?? 0n;
    const streamed = stream.counts.get(id) ?? 0n;
    if (indexed !== streamed)
      throw new DumpError(`channel ${id}: ${indexed} messages through the indexes, ${streamed} front to back (a message missing from a message index?)`);
  }
  if (stream.chunks !== reader.chunkIndexes.length)
    throw new DumpError(`${stream.chunks} chunks front to back, ${reader.chunkIndexes.length} chunk indexes`);
  checks.stream_pass = "ok";
  return checks;
}

// For a chunk CRC mismatch: " (the chunk at byte N)", the first chunk whose records do not
// match their CRC (the library's message names no chunk).
function whichChunk(bytes, reader, message) {
  if (!/chunk CRC/.test(message)) return "";
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  for (const ci of reader.chunkIndexes) {
    const at = Number(ci.chunkStartOffset) + 9;
    const size = view.getBigUint64(at + 16, true);
    const crc = view.getUint32(at + 24, true);
    const compressionLength = view.getUint32(at + 28, true);
    const recordsAt = at + 32 + compressionLength + 8;
    let records = bytes.subarray(recordsAt, recordsAt + Number(ci.compressedSize));
    try {
      if (ci.compression !== "") records = decompressHandlers[ci.compression](records, size);
    } catch {
      return ` (the chunk at byte ${ci.chunkStartOffset})`;
    }
    if (crc !== 0 && crc32(records) !== crc) return ` (the chunk at byte ${ci.chunkStartOffset})`;
  }
  return "";
}

async function dumpIndexed(path, bytes, { summaryOnly, topics }) {
  const readable = {
    size: async () => BigInt(bytes.byteLength),
    read: async (offset, length) => {
      const start = Number(offset), end = start + Number(length);
      if (end > bytes.byteLength) throw new Error(`read of bytes ${start}..${end} past the end of the file (${bytes.byteLength} bytes)`);
      return bytes.subarray(start, end);
    },
  };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  const decoders = new Decoders(reader.schemasById);
  const messages = [];
  try {
    for await (const m of reader.readMessages({ validateCrcs: true })) messages.push(m);
  } catch (e) {
    throw new DumpError(e.message + whichChunk(bytes, reader, e.message));
  }
  const metadata = [];
  for await (const m of reader.readMetadata()) metadata.push({ name: m.name, metadata: m.metadata });
  const stream = streamRead(bytes, { keepMessages: false });
  const checks = checkIndexed(bytes, reader, messages, stream);
  return {
    file: path, reader: "indexed", file_bytes: bytes.byteLength,
    header: { profile: reader.header.profile, library: reader.header.library },
    schemas: [...reader.schemasById.values()].map(schemaJson),
    channels: [...reader.channelsById.values()].map(channelJson),
    statistics: statisticsJson(reader.statistics),
    chunk_indexes: reader.chunkIndexes.map((c) => ({
      message_start_time: c.messageStartTime, message_end_time: c.messageEndTime,
      chunk_start_offset: c.chunkStartOffset, chunk_length: c.chunkLength,
      message_index_offsets: c.messageIndexOffsets, message_index_length: c.messageIndexLength,
      compression: c.compression, compressed_size: c.compressedSize, uncompressed_size: c.uncompressedSize,
    })),
    summary_offsets: [...reader.summaryOffsetsByOpcode.values()].map((o) => ({
      group_opcode: o.groupOpcode, group: kOpcodeNames[o.groupOpcode] ?? null,
      group_start: o.groupStart, group_length: o.groupLength,
    })),
    metadata,
    checks,
    messages: summaryOnly ? null : decodeAll(messages, reader.channelsById, decoders, topics),
  };
}

function dumpStream(path, bytes, { summaryOnly, topics }) {
  const found = streamRead(bytes, { keepMessages: true });
  if (!found.header) throw new DumpError(`no complete header (the file has ${bytes.byteLength} bytes)`);
  const decoders = new Decoders(found.schemas);
  return {
    file: path, reader: "stream", file_bytes: bytes.byteLength,
    complete: found.complete, stopped_at_byte: found.stopped_at_byte,
    chunks: found.chunks, data_end: found.data_end,
    header: { profile: found.header.profile, library: found.header.library },
    schemas: [...found.schemas.values()].map(schemaJson),
    channels: [...found.channels.values()].map(channelJson),
    statistics: statisticsJson(found.statistics),
    metadata: found.metadata.map((m) => ({ name: m.name, metadata: m.metadata })),
    message_counts: Object.fromEntries([...found.channels.values()].map((c) => [c.topic, found.counts.get(c.id) ?? 0n])),
    messages: summaryOnly ? null : decodeAll(found.messages, found.channels, decoders, topics),
  };
}

async function main(argv) {
  let stream = false, summaryOnly = false, path;
  const topics = [];
  for (let i = 0; i < argv.length; ++i) {
    const a = argv[i];
    if (a === "--stream") stream = true;
    else if (a === "--summary-only") summaryOnly = true;
    else if (a === "--topic") {
      if (i + 1 >= argv.length) { process.stderr.write(`mcap_dump: --topic needs a topic\n${kUsage}\n`); return 2; }
      topics.push(argv[++i]);
    }
    else if (a === "--help" || a === "-h") { process.stdout.write(kUsage + "\n"); return 0; }
    else if (a.startsWith("-")) { process.stderr.write(`mcap_dump: unknown option ${a}\n${kUsage}\n`); return 2; }
    else if (path !== undefined) { process.stderr.write(`mcap_dump: one FILE only (got ${path} and ${a})\n${kUsage}\n`); return 2; }
    else path = a;
  }
  if (path === undefined) { process.stderr.write(`mcap_dump: no FILE\n${kUsage}\n`); return 2; }
  let bytes;
  try {
    bytes = new Uint8Array(await readFile(path));
  } catch (e) {
    process.stderr.write(`mcap_dump: ${path}: cannot read: ${e.message}\n`);
    return 2;
  }
  try {
    const options = { summaryOnly, topics: topics.length > 0 ? new Set(topics) : null };
    const out = stream ? dumpStream(path, bytes, options) : await dumpIndexed(path, bytes, options);
    process.stdout.write(toJson(out) + "\n");
    return 0;
  } catch (e) {
    // A file without its end (a crash): the streaming reader recovers its complete chunks.
    const cut = !stream && /magic|footer|too small|past the end/i.test(e.message);
    process.stderr.write(`mcap_dump: ${path}: ${e.message}${cut ? " (a file cut short reads with --stream)" : ""}\n`);
    return 2;
  }
}

process.exitCode = await main(process.argv.slice(2));
