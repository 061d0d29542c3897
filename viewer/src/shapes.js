// three.js objects for the replay's collision shapes. Cylinders and capsules have their axis
// along the shape frame's z (URDF's convention; three.js builds them along y), a plane is the
// shape frame's xy plane.
import * as THREE from 'three';

export const COLORS = {
  background: 0xeef1f5,
  robot: 0xf07a1a,     // the arm's links: orange (tests/viewer finds the arm by this hue)
  body: 0x2a9d8f,      // other moving bodies
  obstacle: 0x8a97a8,  // obstacles and the robot's base
  ground: 0xd5dae1,
  grid: 0xc2c8d0,
  gridMajor: 0x9aa3ae,
  force: 0xc0143c,     // contact force arrows
};

const materials = {};
function material(role) {
  if (!materials[role]) {
    const color = role === 'robot' ? COLORS.robot : role === 'body' ? COLORS.body : COLORS.obstacle;
    materials[role] = new THREE.MeshStandardMaterial({ color, roughness: 0.55, metalness: 0.05 });
  }
  return materials[role];
}

function geometry(shape) {
  switch (shape.kind) {
    case 'sphere':
      return new THREE.SphereGeometry(shape.radius, 32, 16);
    case 'cylinder':
      return new THREE.CylinderGeometry(shape.radius, shape.radius, shape.length, 32).rotateX(Math.PI / 2);
    case 'capsule':
      return new THREE.CapsuleGeometry(shape.radius, shape.length, 8, 24).rotateX(Math.PI / 2);
    case 'box':
      return new THREE.BoxGeometry(shape.size[0], shape.size[1], shape.size[2]);
    default:
      throw new Error('unknown shape kind ' + shape.kind);
  }
}

/// The drawn object of a shape, posed in its parent frame. A plane (unbounded) is drawn as a
/// square with a grid, centred where the scene is (`around`: { center, radius }).
export function shapeObject(shape, role, around) {
  const object = new THREE.Group();
  object.position.fromArray(shape.p);
  object.quaternion.set(shape.q[1], shape.q[2], shape.q[3], shape.q[0]);
  if (shape.kind === 'plane') {
    const size = Math.ceil(4 * (around ? around.radius : 1));
    // The scene's centre projected onto the plane, in the plane's frame.
    object.updateMatrixWorld();
    const local = object.worldToLocal(around ? around.center.clone() : new THREE.Vector3());
    const ground = new THREE.Mesh(new THREE.PlaneGeometry(size, size),
      new THREE.MeshStandardMaterial({ color: COLORS.ground, roughness: 0.9 }));
    ground.position.set(local.x, local.y, 0);
    ground.receiveShadow = true;
    const grid = new THREE.GridHelper(size, size * 10, COLORS.gridMajor, COLORS.grid);
    grid.rotation.x = Math.PI / 2;
    grid.position.set(local.x, local.y, 0.0005);  // just above, so that it does not flicker
    object.add(ground, grid);
    return object;
  }
  const mesh = new THREE.Mesh(geometry(shape), material(role));
  mesh.castShadow = true;
  mesh.receiveShadow = true;
  object.add(mesh);
  return object;
}

/// A contact force arrow: a shaft and a cone of a few millimetres, drawn over everything (a
/// contact force starts where two bodies touch, inside one of them), along +y of its group
/// before it is pointed.
export class ForceArrow extends THREE.Group {
  constructor() {
    super();
    const material = new THREE.MeshBasicMaterial({ color: COLORS.force, depthTest: false, transparent: true, opacity: 0.9 });
    this.shaft = new THREE.Mesh(new THREE.CylinderGeometry(1, 1, 1, 12).translate(0, 0.5, 0), material);
    this.head = new THREE.Mesh(new THREE.ConeGeometry(1, 1, 16).translate(0, -0.5, 0), material);
    for (const part of [this.shaft, this.head]) {
      part.renderOrder = 1;
      this.add(part);
    }
    this._y = new THREE.Vector3(0, 1, 0);
  }

  /// Points the arrow from `origin` along the unit vector `direction`, `length` [m] long.
  set(origin, direction, length) {
    const head = Math.min(0.05, 0.35 * length);
    const radius = Math.min(0.008, 0.08 * length);
    this.position.copy(origin);
    this.quaternion.setFromUnitVectors(this._y, direction);
    this.shaft.scale.set(radius, length - head, radius);
    this.head.scale.set(2.2 * radius, head, 2.2 * radius);
    this.head.position.set(0, length, 0);
  }
}
