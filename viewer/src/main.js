// The replay page: reads the data the replay writer put in #replay-data (its layout is in
// viewer/lwr_replay/page.py), draws the bodies, obstacles and force arrows with three.js, and
// poses them at the chosen time. The world is z-up in metres, as the FMUs' outputs are.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { Timeline } from './timeline.js';
import { shapeObject, ForceArrow, COLORS } from './shapes.js';
import { buildControls } from './controls.js';

THREE.Object3D.DEFAULT_UP.set(0, 0, 1);

function fail(message) {
  console.error('replay: ' + message);
  const box = document.createElement('div');
  box.className = 'lwr-error';
  box.textContent = message;
  document.body.appendChild(box);
  throw new Error(message);
}

function formatForce(newtons) {
  return newtons >= 100 ? `${Math.round(newtons)} N` : `${newtons.toPrecision(2)} N`;
}

function readData() {
  const element = document.getElementById('replay-data');
  if (!element) fail('no replay data in this page (#replay-data is missing)');
  let data;
  try {
    data = JSON.parse(element.textContent);
  } catch (error) {
    fail('the replay data is not valid JSON: ' + error.message);
  }
  if (data.format !== 'lwr-cosim-replay' || data.version !== 1) fail('unknown replay data format');
  if (!Array.isArray(data.times) || data.times.length === 0) fail('the replay has no frames');
  return data;
}

// Bounds of everything that moves (over all frames) and of the bounded obstacles.
function sceneBounds(data) {
  const box = new THREE.Box3();
  const point = new THREE.Vector3();
  for (const body of data.bodies) {
    for (let i = 0; i + 2 < body.poses.length; i += 7) box.expandByPoint(point.fromArray(body.poses, i));
  }
  for (const obstacle of data.obstacles) {
    for (const shape of obstacle.shapes) {
      if (shape.kind !== 'plane') box.expandByPoint(point.fromArray(shape.p));
    }
  }
  box.expandByScalar(0.15);  // the shapes' own size around their frames
  return box;
}

function main() {
  const data = readData();
  const timeline = new Timeline(data);

  const renderer = new THREE.WebGLRenderer({ antialias: true });
  if (!renderer.getContext()) fail('WebGL is not available in this browser');
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setSize(window.innerWidth, window.innerHeight);
  renderer.shadowMap.enabled = true;
  renderer.shadowMap.type = THREE.PCFShadowMap;
  document.body.appendChild(renderer.domElement);

  const scene = new THREE.Scene();
  scene.background = new THREE.Color(COLORS.background);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8f99, 1.6));

  const bounds = sceneBounds(data);
  const center = bounds.getCenter(new THREE.Vector3());
  const radius = Math.max(bounds.getSize(new THREE.Vector3()).length() / 2, 0.3);

  const sun = new THREE.DirectionalLight(0xffffff, 1.8);
  sun.position.copy(center).add(new THREE.Vector3(1.2, -0.8, 3.0).multiplyScalar(radius));
  sun.target.position.copy(center);
  sun.castShadow = true;
  sun.shadow.mapSize.set(2048, 2048);
  Object.assign(sun.shadow.camera, { left: -2 * radius, right: 2 * radius, top: 2 * radius, bottom: -2 * radius, near: 0.01, far: 10 * radius });
  scene.add(sun, sun.target);

  // Obstacles are fixed in the world; a plane is drawn as a square around the scene.
  let hasGround = false;
  for (const obstacle of data.obstacles) {
    for (const shape of obstacle.shapes) {
      scene.add(shapeObject(shape, 'obstacle', { center, radius }));
      if (shape.kind === 'plane') hasGround = true;
    }
  }
  if (!hasGround) {
    // A reference grid at z = 0 (the world's xy plane), which is not part of the scene.
    const grid = new THREE.GridHelper(Math.ceil(4 * radius), Math.ceil(4 * radius) * 10, COLORS.gridMajor, COLORS.grid);
    grid.rotation.x = Math.PI / 2;
    grid.position.set(center.x, center.y, 0);
    scene.add(grid);
  }
  scene.add(new THREE.AxesHelper(0.2));

  // Bodies: one group per body, posed by its CoM frame; its shapes are children in that frame.
  const bodies = data.bodies.map((body) => {
    const group = new THREE.Group();
    group.name = body.name;
    for (const shape of body.shapes) group.add(shapeObject(shape, body.role));
    scene.add(group);
    return group;
  });

  // Force arrows: the run's median force is 0.15 m long (the page's scale choice multiplies
  // that); impacts can be a hundred times the resting forces, so longer arrows are cut at
  // MAX_ARROW and drawn without their head's full size.
  const MAX_ARROW = 0.6;
  const baseScale = data.typical_force > 0 ? 0.15 / data.typical_force : 0;
  let forceScale = baseScale;
  const arrows = data.forces.map(() => {
    const arrow = new ForceArrow();
    arrow.visible = false;
    scene.add(arrow);
    return arrow;
  });

  const camera = new THREE.PerspectiveCamera(40, window.innerWidth / window.innerHeight, 0.01, 100);
  camera.position.copy(center).add(new THREE.Vector3(0.9, -2.2, 0.9).normalize().multiplyScalar(2.4 * radius));
  const orbit = new OrbitControls(camera, renderer.domElement);
  orbit.target.copy(center);
  orbit.enableDamping = true;
  orbit.update();

  const pose = { p: new THREE.Vector3(), q: new THREE.Quaternion() };
  const arrowState = { origin: new THREE.Vector3(), force: new THREE.Vector3() };
  let showForces = true;
  function applyTime(t) {
    const at = timeline.locate(t);
    bodies.forEach((group, i) => {
      timeline.pose(data.bodies[i].poses, at, pose);
      group.position.copy(pose.p);
      group.quaternion.copy(pose.q);
    });
    arrows.forEach((arrow, i) => {
      timeline.arrow(data.forces[i].arrows, at, arrowState);
      const size = arrowState.force.length();
      const length = Math.min(size * forceScale, MAX_ARROW);
      arrow.visible = showForces && length > 1e-3;
      if (!arrow.visible) return;
      arrow.set(arrowState.origin, arrowState.force.divideScalar(size), length);
    });
  }

  const waiting = [];
  const ui = buildControls(data, timeline, {
    onTime: applyTime,
    onForces: (on) => { showForces = on; applyTime(timeline.time); },
    onForceScale: (factor) => { forceScale = baseScale * factor; applyTime(timeline.time); return forceLegend(); },
    forceLegend: forceLegend(),
  });
  function forceLegend() {
    return forceScale > 0 ? `0.1 m = ${formatForce(0.1 / forceScale)}, cut at ${MAX_ARROW} m` : '';
  }

  const hash = /(?:^#|&)t=([0-9.eE+-]+)/.exec(window.location.hash);
  timeline.seek(hash ? Number(hash[1]) : timeline.start);
  applyTime(timeline.time);
  ui.refresh();

  window.addEventListener('resize', () => {
    camera.aspect = window.innerWidth / window.innerHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(window.innerWidth, window.innerHeight);
  });

  let last = performance.now();
  renderer.setAnimationLoop((now) => {
    const dt = Math.min((now - last) / 1000, 0.1);
    last = now;
    if (timeline.advance(dt)) {
      applyTime(timeline.time);
      ui.refresh();
    }
    orbit.update();
    renderer.render(scene, camera);
    while (waiting.length) waiting.shift()();
  });

  // For scripts and tests: seek, play, and wait until a frame has been drawn.
  window.lwrReplay = {
    start: timeline.start,
    stop: timeline.stop,
    frames: data.times.length,
    get time() { return timeline.time; },
    get playing() { return timeline.playing; },
    seek(t) { timeline.seek(t); applyTime(timeline.time); ui.refresh(); },
    play() { timeline.play(); ui.refresh(); },
    pause() { timeline.pause(); ui.refresh(); },
    setSpeed(s) { timeline.speed = s; ui.refresh(); },
    get forceScale() { return forceScale; },
    rendered() { return new Promise((resolve) => waiting.push(resolve)); },
    bodies: data.bodies.map((b) => b.name),
  };
  document.body.dataset.ready = 'true';
}

main();
