// The page's controls: play/pause, the time slider, the playback speed, the force arrows
// switch, and the keys (space: play/pause, arrows: one frame back or on, Home/End).
const STYLE = `
html, body { margin: 0; height: 100%; overflow: hidden; font: 13px system-ui, sans-serif; color: #1d232b; }
canvas { display: block; }
.lwr-title { position: fixed; top: 10px; left: 12px; background: rgba(255,255,255,0.8); padding: 6px 10px;
  border-radius: 6px; pointer-events: none; }
.lwr-title b { font-size: 14px; }
.lwr-bar { position: fixed; left: 12px; right: 12px; bottom: 12px; display: flex; gap: 10px; align-items: center;
  background: rgba(255,255,255,0.88); padding: 8px 12px; border-radius: 8px; box-shadow: 0 1px 4px rgba(0,0,0,0.15); }
.lwr-bar button { width: 72px; font: inherit; padding: 4px 0; }
.lwr-bar input[type=range] { flex: 1; }
.lwr-time { font-variant-numeric: tabular-nums; min-width: 150px; text-align: right; }
.lwr-legend { color: #5b6470; }
.lwr-error { position: fixed; top: 40%; left: 10%; right: 10%; padding: 16px; background: #fde2e2; color: #8a1c1c;
  border: 1px solid #e0a0a0; border-radius: 6px; font-size: 15px; }
`;

function element(tag, props = {}, parent = null) {
  const e = Object.assign(document.createElement(tag), props);
  if (parent) parent.appendChild(e);
  return e;
}

function plural(n, one, many) {
  return `${n} ${n === 1 ? one : many}`;
}

export function buildControls(data, timeline, { onTime, onForces, onForceScale, forceLegend }) {
  element('style', { textContent: STYLE }, document.head);

  const title = element('div', { className: 'lwr-title' }, document.body);
  element('b', { textContent: data.title || 'lwr-cosim replay' }, title);
  element('div', { textContent: `${plural(data.bodies.length, "body", "bodies")}, ${plural(data.obstacles.length, "obstacle", "obstacles")}; drag to orbit, wheel to zoom, right-drag to pan` }, title);

  const bar = element('div', { className: 'lwr-bar' }, document.body);
  const play = element('button', { id: 'lwr-play', title: 'play / pause (space)' }, bar);
  const slider = element('input', { id: 'lwr-time', type: 'range', min: String(timeline.start), max: String(timeline.stop), step: 'any' }, bar);
  const readout = element('span', { className: 'lwr-time' }, bar);
  const speed = element('select', { id: 'lwr-speed', title: 'playback speed' }, bar);
  for (const s of [0.05, 0.1, 0.25, 0.5, 1, 2, 4]) element('option', { value: String(s), textContent: `${s}\u00d7`, selected: s === 1 }, speed);
  if (data.forces.length) {
    const label = element('label', {}, bar);
    const box = element('input', { id: 'lwr-forces', type: 'checkbox', checked: true }, label);
    label.append(' forces');
    box.addEventListener('change', () => onForces(box.checked));
    const scale = element('select', { id: 'lwr-force-scale', title: 'length of the force arrows' }, bar);
    for (const s of [0.25, 0.5, 1, 2, 4]) element('option', { value: String(s), textContent: `arrows ${s}\u00d7`, selected: s === 1 }, scale);
    const legend = element('span', { className: 'lwr-legend', textContent: forceLegend }, bar);
    scale.addEventListener('change', () => { legend.textContent = onForceScale(Number(scale.value)); });
  }

  const digits = timeline.stop - timeline.start < 10 ? 3 : 2;
  function refresh() {
    play.textContent = timeline.playing ? 'Pause' : 'Play';
    slider.value = String(timeline.time);
    speed.value = String(timeline.speed);
    readout.textContent = `t = ${timeline.time.toFixed(digits)} / ${timeline.stop.toFixed(digits)} s`;
  }
  function toggle() {
    if (timeline.playing) timeline.pause();
    else timeline.play();
    refresh();
  }
  function seek(t) {
    timeline.seek(t);
    onTime(timeline.time);
    refresh();
  }
  function step(frames) {
    const at = timeline.locate(timeline.time);
    const i = Math.min(Math.max(at.i + (frames < 0 && at.a > 0 ? frames + 1 : frames), 0), timeline.times.length - 1);
    timeline.pause();
    seek(timeline.times[i]);
  }

  play.addEventListener('click', toggle);
  slider.addEventListener('input', () => seek(Number(slider.value)));
  speed.addEventListener('change', () => { timeline.speed = Number(speed.value); refresh(); });
  window.addEventListener('keydown', (event) => {
    if (event.target instanceof HTMLInputElement && event.target.type !== 'range' && event.target.type !== 'checkbox') return;
    if (event.key === ' ') toggle();
    else if (event.key === 'ArrowRight') step(1);
    else if (event.key === 'ArrowLeft') step(-1);
    else if (event.key === 'Home') seek(timeline.start);
    else if (event.key === 'End') seek(timeline.stop);
    else return;
    event.preventDefault();
  });
  return { refresh };
}
