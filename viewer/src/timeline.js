// Simulated time of the replay: where the playhead is, how fast it runs, and the poses and
// arrows at that time, interpolated between the recorded frames (positions linearly,
// orientations along the shorter great arc).
import * as THREE from 'three';

export class Timeline {
  constructor(data) {
    this.times = data.times;
    this.start = this.times[0];
    this.stop = this.times[this.times.length - 1];
    this.time = this.start;
    this.speed = 1;
    this.playing = false;
    this._q0 = new THREE.Quaternion();
    this._q1 = new THREE.Quaternion();
  }

  seek(t) {
    const value = Number(t);
    this.time = Number.isFinite(value) ? Math.min(Math.max(value, this.start), this.stop) : this.start;
  }

  play() {
    if (this.time >= this.stop) this.time = this.start;  // play again from the start
    this.playing = true;
  }

  pause() {
    this.playing = false;
  }

  /// Moves the playhead by dt seconds of wall time; true when the time changed.
  advance(dt) {
    if (!this.playing) return false;
    this.time = Math.min(this.time + dt * this.speed, this.stop);
    if (this.time >= this.stop) this.playing = false;
    return true;
  }

  /// The frame interval holding t: frame i and the fraction a of the way to frame i + 1.
  locate(t) {
    const times = this.times;
    if (times.length === 1 || t <= times[0]) return { i: 0, a: 0 };
    if (t >= times[times.length - 1]) return { i: times.length - 1, a: 0 };
    let lo = 0;
    let hi = times.length - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (times[mid] <= t) lo = mid;
      else hi = mid;
    }
    return { i: lo, a: (t - times[lo]) / (times[hi] - times[lo]) };
  }

  /// Pose (7 numbers per frame: x, y, z, qw, qx, qy, qz) at `at` into out.p, out.q.
  pose(poses, at, out) {
    const i = 7 * at.i;
    out.p.fromArray(poses, i);
    this._q0.set(poses[i + 4], poses[i + 5], poses[i + 6], poses[i + 3]);
    if (at.a > 0) {
      const j = i + 7;
      out.p.lerp(new THREE.Vector3(poses[j], poses[j + 1], poses[j + 2]), at.a);
      this._q1.set(poses[j + 4], poses[j + 5], poses[j + 6], poses[j + 3]);
      this._q0.slerp(this._q1, at.a);  // slerp takes the shorter arc
    }
    out.q.copy(this._q0).normalize();
  }

  /// Arrow (6 numbers per frame: point x, y, z, force x, y, z) at `at` into out.origin, out.force.
  arrow(arrows, at, out) {
    const i = 6 * at.i;
    out.origin.fromArray(arrows, i);
    out.force.fromArray(arrows, i + 3);
    if (at.a > 0) {
      out.origin.lerp(new THREE.Vector3().fromArray(arrows, i + 6), at.a);
      out.force.lerp(new THREE.Vector3().fromArray(arrows, i + 9), at.a);
    }
  }
}
