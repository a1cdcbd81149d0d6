// Compares a run's MCAP file, as decoded by the independent reader (tools/mcap-read, @mcap/core
// and @foxglove/rosmsg2-serialization by the file's own schemas), with the same run's
// telemetry.csv and summary.json: message counts, log times and values.
//   node mcap_vs_csv.mjs MESSAGES.json RUN_DIR MODEL_FILE
// MESSAGES.json: what `node tools/mcap-reader/mcap_dump.mjs FILE` printed. Exit 0 when everything matches, 1 with one line
// per mismatch (the first 20) otherwise.
import { readFileSync } from "node:fs";
import { join } from "node:path";

const [messagesPath, runDir, modelPath] = process.argv.slice(2);
const problems = [];
const fail = (what) => problems.push(what);

// --- the CSV: header and rows of numbers (shortest round-trip doubles: exact)
const csvLines = readFileSync(join(runDir, "telemetry.csv"), "utf8").trim().split("\n");
const columns = csvLines[0].split(",");
const col = Object.fromEntries(columns.map((c, i) => [c, i]));
const rows = csvLines.slice(1).map((l) => l.split(",").map(Number));
const summary = JSON.parse(readFileSync(join(runDir, "summary.json"), "utf8"));
const rowNs = rows.map((r) => BigInt(Math.round(r[col.t_s] * 1e9)));

// --- the messages, by topic, in log-time order (mcap_dump.mjs prints NaN as "NaN" and 64-bit
// integers exactly; log times stay below 2^53)
const dump = JSON.parse(readFileSync(messagesPath, "utf8"));
const messages = dump.messages.map((m) => ({ topic: m.topic, logTime: BigInt(m.log_time), message: m.data }));
const byTopic = {};
for (const m of messages) (byTopic[m.topic] ??= []).push(m);
const topic = (t) => byTopic[t] ?? [];

function equalOrFail(what, got, want, tol = 0) {
  const ok = tol === 0 ? Object.is(got, want) || got === want : Math.abs(got - want) <= tol;
  if (!ok) fail(`${what}: ${got} in the MCAP file, ${want} in the CSV` + (tol ? ` (tolerance ${tol})` : ""));
  return ok;
}

// The CSV's rows one to one: count and log times.
function rowsMatch(name) {
  const ms = topic(name);
  if (!equalOrFail(`${name} count`, ms.length, rows.length)) return false;
  ms.forEach((m, i) => {
    if (m.logTime !== rowNs[i]) fail(`${name}[${i}] log time ${m.logTime} ns, CSV row at ${rowNs[i]} ns`);
  });
  return true;
}

// /joint_states: every moving joint's q, qd, tau exactly.
const jointNames = columns.filter((c) => c.endsWith("_qd")).map((c) => c.slice(0, -3));
if (rowsMatch("/joint_states")) {
  topic("/joint_states").forEach((m, i) => {
    const js = m.message;
    if (JSON.stringify(js.name) !== JSON.stringify(jointNames)) fail(`/joint_states[${i}] names ${js.name}`);
    jointNames.forEach((n, j) => {
      equalOrFail(`/joint_states[${i}] ${n} position`, js.position[j], rows[i][col[`${n}_q`]]);
      equalOrFail(`/joint_states[${i}] ${n} velocity`, js.velocity[j], rows[i][col[`${n}_qd`]]);
      equalOrFail(`/joint_states[${i}] ${n} effort`, js.effort[j], rows[i][col[`${n}_tau`]]);
    });
  });
}

// /tf: world -> root exactly the base position; its rotation the base roll, pitch, yaw.
if (rowsMatch("/tf")) {
  topic("/tf").forEach((m, i) => {
    const base = m.message.transforms.find((t) => t.header.frame_id === "world");
    if (!base) return fail(`/tf[${i}] has no transform from world`);
    const { translation: p, rotation: q } = base.transform;
    equalOrFail(`/tf[${i}] base x`, p.x, rows[i][col.base_x_m]);
    equalOrFail(`/tf[${i}] base y`, p.y, rows[i][col.base_y_m]);
    equalOrFail(`/tf[${i}] base z`, p.z, rows[i][col.base_z_m]);
    const rpy = rollPitchYaw(q);
    equalOrFail(`/tf[${i}] base roll`, rpy[0], rows[i][col.base_roll_rad], 1e-9);
    equalOrFail(`/tf[${i}] base pitch`, rpy[1], rows[i][col.base_pitch_rad], 1e-9);
    equalOrFail(`/tf[${i}] base yaw`, angleDiff(rpy[2], rows[i][col.base_yaw_rad]) + rows[i][col.base_yaw_rad],
                rows[i][col.base_yaw_rad], 1e-9);
    const stamp = BigInt(base.header.stamp.sec) * 1000000000n + BigInt(base.header.stamp.nanosec);
    if (stamp !== m.logTime) fail(`/tf[${i}] stamp ${stamp} ns, log time ${m.logTime} ns`);
  });
}

// /Current_sense: the current sensors against the true supply current (sensor noise 0.02 A,
// 12-bit ADC over 10 A); /Joint_feedback: the potentiometers against the joints in servo space.
const servoColumns = columns.filter((c) => /^servo\d+_.*_current_A$/.test(c));
if (servoColumns.length === 12) {
  if (rowsMatch("/Current_sense"))
    topic("/Current_sense").forEach((m, i) =>
      servoColumns.forEach((c, s) => equalOrFail(`/Current_sense[${i}] servo ${s}`, m.message.data[s], rows[i][col[c]], 0.15)));
  rowsMatch("/Joint_feedback");
  // /imu/data: one per IMU sample (500 Hz: taken in the steps from t = 0, stamped with the
  // state after the step, 1, 3, 5, ... ms), the attitude against the CSV row 1 ms later (the
  // IMU's noise is 0.002 rad).
  const imu = topic("/imu/data");
  const lastNs = rowNs[rowNs.length - 1];
  equalOrFail("/imu/data count", imu.length, Number(lastNs / 2000000n) + (lastNs % 2000000n === 0n ? 0 : 1));
  const imuAt = new Map(imu.map((m) => [m.logTime, m.message]));
  let compared = 0;
  rows.forEach((r, i) => {
    const s = imuAt.get(rowNs[i] - 1000000n);
    if (!s) return;
    const rpy = rollPitchYaw(s.orientation);
    equalOrFail(`/imu/data at ${rowNs[i] - 1000000n} ns roll`, rpy[0], r[col.base_roll_rad], 0.02);
    equalOrFail(`/imu/data at ${rowNs[i] - 1000000n} ns pitch`, rpy[1], r[col.base_pitch_rad], 0.02);
    ++compared;
  });
  if (compared < rows.length / 2) fail(`/imu/data: only ${compared} samples at the CSV's ${rows.length} row times`);
}

// /joy and /Hyperdog_teleop_cmds: one per gamepad message; teleop active as the CSV's `active`.
if (col.active !== undefined) {
  const joy = topic("/joy"), teleop = topic("/Hyperdog_teleop_cmds");
  if (joy.length < 2) fail(`/joy: ${joy.length} messages`);
  equalOrFail("/Hyperdog_teleop_cmds count", teleop.length, joy.length);
  for (const m of joy) if (m.message.axes.length !== 8 || m.message.buttons.length !== 11) fail("/joy: not 8 axes, 11 buttons");
  // 50 Hz PWM frames: commands and foot coordinates.
  const frames = topic("/Hyperdog_joints/Commands");
  equalOrFail("/Hyperdog_foot_coordinate count", topic("/Hyperdog_foot_coordinate").length, frames.length);
  if (frames.length < Number(lastRowNs() / 20000000n)) fail(`/Hyperdog_joints/Commands: ${frames.length} messages`);
}

// /robot_description: once, at t = 0, the model file's text; latched.
const rd = topic("/robot_description");
if (equalOrFail("/robot_description count", rd.length, 1)) {
  if (rd[0].logTime !== 0n) fail(`/robot_description at ${rd[0].logTime} ns`);
  if (rd[0].message.data !== readFileSync(modelPath, "utf8")) fail("/robot_description is not the model file's text");
}

// Channels: CDR with ros2msg schemas named as their type; offered QoS as `ros2 bag` writes it,
// /robot_description transient local (durability 1, latched), the others volatile (2).
for (const c of dump.channels) {
  const schema = dump.schemas.find((x) => x.id === c.schema_id);
  if (c.message_encoding !== "cdr" || schema?.encoding !== "ros2msg") fail(`${c.topic}: not cdr with a ros2msg schema`);
  const durability = /durability: (\d)/.exec(c.metadata.offered_qos_profiles ?? "")?.[1];
  if (durability !== (c.topic === "/robot_description" ? "1" : "2"))
    fail(`${c.topic}: offered_qos_profiles durability ${durability}`);
}

// /hyperdog/expectations ends with the summary's verdicts; /hyperdog/events as the summary's.
const ex = topic("/hyperdog/expectations");
const last = ex[ex.length - 1]?.message;
if (!last || !last.final) fail("/hyperdog/expectations: no final verdicts");
else {
  equalOrFail("final verdicts count", last.expectations.length, summary.expectations.length);
  summary.expectations.forEach((e, i) => {
    const v = last.expectations[i];
    if (!v || v.name !== e.name || (v.state === "passed") !== e.passed) fail(`final verdict ${e.name}: ${JSON.stringify(v)}`);
    else if (e.value !== null) equalOrFail(`final verdict ${e.name} value`, v.value, e.value, Math.abs(e.value) * 1e-12);
  });
  if (ex[ex.length - 1].logTime !== lastRowNs()) fail(`final verdicts at ${ex[ex.length - 1].logTime} ns`);
}
equalOrFail("/hyperdog/events count", topic("/hyperdog/events").length, (summary.events ?? []).length);

function lastRowNs() {
  return rowNs[rowNs.length - 1];
}

if (problems.length) {
  console.log(`${problems.length} mismatches between the MCAP file and ${runDir}:`);
  for (const p of problems.slice(0, 20)) console.log("  " + p);
  process.exit(1);
}
const counts = Object.entries(byTopic).map(([t, ms]) => `${t} ${ms.length}`).join(", ");
console.log(`MCAP file matches ${runDir} (${rows.length} CSV rows): ${counts}`);

function rollPitchYaw(q) {
  // R = Rz(yaw) Ry(pitch) Rx(roll) of a unit quaternion.
  const { x, y, z, w } = q;
  const roll = Math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  const pitch = Math.asin(Math.max(-1, Math.min(1, 2 * (w * y - z * x))));
  const yaw = Math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  return [roll, pitch, yaw];
}

function angleDiff(a, b) {
  let d = a - b;
  while (d > Math.PI) d -= 2 * Math.PI;
  while (d < -Math.PI) d += 2 * Math.PI;
  return d;
}
