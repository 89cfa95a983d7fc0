// The fourlegs live monitor (docs/monitor.md): draws the frames the launcher (or a replay)
// streams as Server-Sent Events on /events, and sends console lines to /console and replay
// controls to /control. Plain JavaScript, nothing from the internet.
"use strict";

const svgNs = "http://www.w3.org/2000/svg";
let field = null;  // the geometry, from the stream's first event
const marks = new Map();  // "blue-2" -> its SVG elements

function el(tag, attributes, parent) {
  const node = document.createElementNS(svgNs, tag);
  for (const [key, value] of Object.entries(attributes)) node.setAttribute(key, value);
  if (parent) parent.appendChild(node);
  return node;
}

// World cm -> SVG units: x to the right, y up (blue defends the bottom).
function sx(x) { return x - field.carpet[0]; }
function sy(y) { return field.carpet[3] - y; }

function drawField(geometry) {
  field = geometry;
  const [minX, minY, maxX, maxY] = field.carpet;
  const svg = document.getElementById("field");
  svg.setAttribute("viewBox", `0 0 ${maxX - minX} ${maxY - minY}`);
  const root = document.getElementById("static");
  root.replaceChildren();
  const line = { stroke: "white", "stroke-width": 2.5, fill: "none" };
  const w = field.width_cm, l = field.length_cm;
  el("rect", { x: sx(0), y: sy(l), width: w, height: l, ...line }, root);
  el("line", { x1: sx(0), y1: sy(l / 2), x2: sx(w), y2: sy(l / 2), ...line }, root);
  el("circle", { cx: sx(w / 2), cy: sy(l / 2), r: field.centre_circle_radius_cm, ...line }, root);
  const gw = field.goal_width_cm, gd = field.goal_depth_cm, bw = field.goal_box_width_cm, bd = field.goal_box_depth_cm;
  el("rect", { x: sx(w / 2 - bw / 2), y: sy(bd), width: bw, height: bd, ...line }, root);
  el("rect", { x: sx(w / 2 - bw / 2), y: sy(l), width: bw, height: bd, ...line }, root);
  el("rect", { x: sx(w / 2 - gw / 2), y: sy(0), width: gw, height: gd, fill: "#1e78e6" }, root);
  el("rect", { x: sx(w / 2 - gw / 2), y: sy(l + gd), width: gw, height: gd, fill: "#f0dc00" }, root);
}

function markOf(robot) {
  const key = `${robot.team}-${robot.player}`;
  if (marks.has(key)) return marks.get(key);
  const layer = document.getElementById("dynamic");
  const colour = robot.team === "blue" ? "#1e6cff" : "#e53935";
  const link = el("line", { stroke: colour, "stroke-width": 1, "stroke-dasharray": "3 3", opacity: 0.8 }, layer);
  const ghost = el("g", { id: `belief-${key}`, class: "belief", opacity: 0.9 }, layer);
  el("circle", { r: 11, fill: "none", stroke: colour, "stroke-width": 2, "stroke-dasharray": "4 3" }, ghost);
  el("line", { x1: 0, y1: 0, x2: 18, y2: 0, stroke: colour, "stroke-width": 2, "stroke-dasharray": "4 3" }, ghost);
  const ghostBall = el("circle", { id: `belief-ball-${key}`, r: 5, fill: "none", stroke: "#ff9800", "stroke-width": 1.5,
                                   "stroke-dasharray": "2 2" }, layer);
  const body = el("g", { id: `robot-${key}`, class: "robot" }, layer);
  el("rect", { x: -field.robot_length_cm / 2, y: -field.robot_width_cm / 2, width: field.robot_length_cm,
               height: field.robot_width_cm, rx: 4, fill: colour, stroke: "black", "stroke-width": 1 }, body);
  el("line", { x1: 0, y1: 0, x2: 24, y2: 0, stroke: "white", "stroke-width": 2.5 }, body);
  const number = el("text", { "text-anchor": "middle", "dominant-baseline": "central", "font-size": 13,
                              fill: "white", "font-weight": "bold" }, layer);
  number.textContent = robot.player;
  const mark = { body, ghost, ghostBall, link, number };
  marks.set(key, mark);
  return mark;
}

function place(node, x, y, headingDeg) {
  node.setAttribute("transform", `translate(${sx(x).toFixed(1)} ${sy(y).toFixed(1)}) rotate(${(-headingDeg).toFixed(1)})`);
  node.dataset.x = x.toFixed(1);
  node.dataset.y = y.toFixed(1);
}

function show(node, visible) { node.style.display = visible ? "" : "none"; }

function minutesSeconds(seconds) {
  const s = Math.max(0, Math.floor(seconds));
  return `${Math.floor(s / 60)}:${String(s % 60).padStart(2, "0")}`;
}

function drawFrame(frame) {
  if (!field) return;
  const game = frame.game;
  if (game) {
    document.getElementById("score").textContent = `${game.score.blue} - ${game.score.red}`;
    document.getElementById("state").textContent = game.state;
    document.getElementById("half").textContent = game.first_half ? "first half" : "second half";
    document.getElementById("clock").textContent = `${minutesSeconds(game.secs_remaining)} left`;
    document.getElementById("game-time").textContent = `game ${minutesSeconds(game.game_time_ms / 1000)}`;
  }
  const layer = document.getElementById("dynamic");
  let ball = document.getElementById("ball");
  if (!ball) ball = el("circle", { id: "ball", r: field.ball_radius_cm * 1.4, fill: "#ff8c00", stroke: "black" }, layer);
  if (frame.ball && frame.ball.x !== null) {
    ball.setAttribute("cx", sx(frame.ball.x));
    ball.setAttribute("cy", sy(frame.ball.y));
    layer.appendChild(ball);  // on top
  }
  const penalties = new Map((game ? game.penalties : []).map((p) => [`${p.team}-${p.player}`, p]));
  const rows = [];
  for (const robot of frame.robots) {
    const key = `${robot.team}-${robot.player}`;
    const mark = markOf(robot);
    const here = robot.active && robot.x !== undefined && robot.x !== null;
    show(mark.body, here);
    show(mark.number, here);
    if (here) {
      place(mark.body, robot.x, robot.y, robot.h);
      mark.number.setAttribute("x", sx(robot.x));
      mark.number.setAttribute("y", sy(robot.y) - 16);
    }
    const belief = robot.belief;
    const believes = belief && belief.x !== null && belief.y !== null;
    show(mark.ghost, believes);
    show(mark.link, believes && here);
    if (believes) {
      place(mark.ghost, belief.x, belief.y, belief.h ?? 0);
      if (here) {
        mark.link.setAttribute("x1", sx(robot.x)); mark.link.setAttribute("y1", sy(robot.y));
        mark.link.setAttribute("x2", sx(belief.x)); mark.link.setAttribute("y2", sy(belief.y));
      }
    }
    const believedBall = believes && belief.ball && belief.ball.x !== null;
    show(mark.ghostBall, believedBall);
    if (believedBall) {
      mark.ghostBall.setAttribute("cx", sx(belief.ball.x));
      mark.ghostBall.setAttribute("cy", sy(belief.ball.y));
    }
    const penalty = penalties.get(key);
    rows.push(`<tr class="${robot.team}" id="row-${key}"><td>${robot.team} ${robot.player}</td>` +
      `<td class="role">${belief ? belief.role : "-"}</td>` +
      `<td>${belief ? (belief.time_to_reach_ball_ms / 1000).toFixed(1) + " s" : "-"}</td>` +
      `<td>${belief ? (belief.lost_ball ? "lost" : belief.seen_ball ? "seen" : "-") : "-"}</td>` +
      `<td>${penalty ? `${penalty.penalty} (${penalty.secs_left} s)` : ""}</td>` +
      `<td>${belief && belief.error_cm != null ? belief.error_cm.toFixed(0) + " cm" : "-"}</td>` +
      `<td class="activity">${belief ? escapeHtml(belief.activity) : ""}</td></tr>`);
  }
  document.querySelector("#robots tbody").innerHTML = rows.join("");
  for (const answer of frame.console) {
    const key = `${answer.line}|${answer.text}`;
    if (consoleSeen.has(key)) continue;
    consoleSeen.add(key);
    consoleEntries.push({ text: `${answer.verdict || ""} ${answer.text}`.trim(), className: answer.verdict });
  }
  fillList("console-log", consoleEntries.slice(-30), (entry) => [entry.text, entry.className]);
  fillList("events", frame.events, (entry) => [`${minutesSeconds(entry.game_time_ms / 1000)} ${entry.text}`, ""]);
  if (frame.replay) showReplay(frame.replay);
}

function escapeHtml(text) {
  return String(text).replace(/[&<>"]/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;" })[c]);
}

function fillList(id, entries, describe) {
  const list = document.getElementById(id);
  list.replaceChildren(...entries.slice().reverse().map((entry) => {
    const [text, className] = describe(entry);
    const item = document.createElement("li");
    item.textContent = text;
    if (className) item.className = className;
    return item;
  }));
}

// The console's log: the lines this page sent, and the controller's answers as they come.
const consoleEntries = [];
const consoleSeen = new Set();

let seeking = false;
function showReplay(replay) {
  document.getElementById("play").textContent = replay.playing ? "pause" : "play";
  const speed = document.getElementById("speed");
  if (document.activeElement !== speed && [...speed.options].some((o) => Number(o.value) === replay.speed)) {
    speed.value = String(replay.speed);
  }
  const seek = document.getElementById("seek");
  seek.max = replay.end_s;
  if (!seeking) seek.value = replay.position_s;
  document.getElementById("position").textContent =
    `${minutesSeconds(replay.position_s)} / ${minutesSeconds(replay.end_s)} at ${replay.speed}x`;
}

async function post(path, body) {
  const response = await fetch(path, { method: "POST", body });
  let answer = {};
  try { answer = await response.json(); } catch (e) { answer = { ok: false, error: `the monitor answered ${response.status}` }; }
  return answer;
}

function control(action, value) {
  return post("/control", JSON.stringify(value === undefined ? { action } : { action, value }));
}

document.getElementById("console-form").addEventListener("submit", async (event) => {
  event.preventDefault();
  const input = document.getElementById("console-input");
  const errorLine = document.getElementById("console-error");
  const answer = await post("/console", input.value);
  errorLine.textContent = answer.ok ? "" : answer.error;
  consoleEntries.push({ text: `> ${input.value}${answer.ok ? "" : ": " + answer.error}`, className: answer.ok ? "sent" : "FAIL" });
  fillList("console-log", consoleEntries.slice(-30), (entry) => [entry.text, entry.className]);
  if (answer.ok) input.value = "";
});

document.getElementById("play").addEventListener("click", () => {
  const playing = document.getElementById("play").textContent === "pause";
  control(playing ? "pause" : "play");
});
document.getElementById("speed").addEventListener("change", (event) => control("speed", Number(event.target.value)));
const seek = document.getElementById("seek");
seek.addEventListener("input", () => { seeking = true; });
seek.addEventListener("change", () => { seeking = false; control("seek", Number(seek.value)); });

const stream = new EventSource("/events");
stream.addEventListener("field", (event) => {
  const hello = JSON.parse(event.data);
  drawField(hello.field);
  document.getElementById("mode").textContent = hello.replay ? "replay" : "live";
  document.getElementById("replay").hidden = !hello.replay;
  document.getElementById("console-form").hidden = hello.replay;
});
stream.onmessage = (event) => {
  window.fourlegsFrame = JSON.parse(event.data);
  drawFrame(window.fourlegsFrame);
};
stream.onopen = () => { document.getElementById("connection").textContent = "connected"; };
stream.onerror = () => { document.getElementById("connection").textContent = "disconnected: the match has ended or the monitor stopped"; };
