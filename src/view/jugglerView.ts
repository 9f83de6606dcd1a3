// three.js renderer of a SceneSnapshot: one scene, two cameras (2D orthographic front view in
// metres, 3D perspective with orbit controls), balls coloured by the caller, optional trails.
// It only reads snapshots; it never steps or changes the simulation.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { BALL_DROPPED, BALL_STORED, type SceneSnapshot } from '../sim/snapshot';
import { FrontFrame } from './frontFrame';
import {
  BACKGROUND,
  BODY_COLOUR,
  DROPPED_COLOUR,
  FALLBACK_BALL_COLOUR,
  TRAIL_POINTS,
} from './palette';
import type { SceneView, ViewMode } from './sceneView';
import { TrailBuffer } from './trailBuffer';

export type { ViewMode } from './sceneView';

/** Radius of the drawn arm links, metres (drawing only; the physics has its own shapes). */
const ARM_RADIUS_M = 0.035;
/** Drawn torso thickness and its gap behind the arms' plane, metres (drawing only). */
const TORSO_DEPTH_M = 0.22;
const TORSO_GAP_M = 0.06;

export interface JugglerViewOptions {
  mode: ViewMode;
  trails: boolean;
  /** Makes the renderer (default: three's WebGLRenderer on the canvas; tests pass a fake). */
  renderer?: (canvas: HTMLCanvasElement) => THREE.WebGLRenderer;
  /** Drawing-buffer pixels per CSS pixel (default: the screen's, at most 2; exports pass 1). */
  pixelRatio?: number;
}

function webGlRenderer(canvas: HTMLCanvasElement): THREE.WebGLRenderer {
  return new THREE.WebGLRenderer({ canvas, antialias: true });
}

export class JugglerView implements SceneView {
  readonly renderer: THREE.WebGLRenderer;
  private readonly scene = new THREE.Scene();
  private readonly ortho = new THREE.OrthographicCamera(-1, 1, 1, -1, -10, 10);
  private readonly perspective = new THREE.PerspectiveCamera(45, 1, 0.05, 100);
  private readonly controls: OrbitControls;
  private readonly bodyMaterial = new THREE.MeshStandardMaterial({ color: BODY_COLOUR });
  private readonly linkGeometry = new THREE.CylinderGeometry(1, 1, 1, 12);
  private readonly jointGeometry = new THREE.SphereGeometry(1, 12, 8);
  private readonly ballGeometry = new THREE.SphereGeometry(1, 20, 14);
  private readonly links: THREE.Mesh[] = [];
  private readonly joints: THREE.Mesh[] = [];
  private readonly balls: THREE.Mesh[] = [];
  private readonly trails: { line: THREE.Line; buffer: TrailBuffer }[] = [];
  private readonly head: THREE.Mesh;
  private torso: THREE.Mesh | null = null;
  private torsoKey = '';
  private mode: ViewMode;
  private showTrails: boolean;
  /** The 2D view's window (shared with the flat view). */
  private readonly frontFrame = new FrontFrame();
  private width = 1;
  private height = 1;

  constructor(canvas: HTMLCanvasElement, options: JugglerViewOptions) {
    this.mode = options.mode;
    this.showTrails = options.trails;
    this.renderer = (options.renderer ?? webGlRenderer)(canvas);
    this.renderer.setPixelRatio(
      options.pixelRatio ?? Math.min(2, globalThis.devicePixelRatio || 1),
    );
    this.scene.background = new THREE.Color(BACKGROUND);

    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8070, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(2, 5, 4);
    this.scene.add(sun);

    const floor = new THREE.GridHelper(6, 12, 0xb8b0a0, 0xd8d2c6);
    this.scene.add(floor);

    this.head = new THREE.Mesh(this.jointGeometry, this.bodyMaterial);
    this.scene.add(this.head);

    this.ortho.position.set(0, 0, 5);
    this.perspective.position.set(1.4, 1.8, 2.8);
    this.controls = new OrbitControls(this.perspective, canvas);
    this.controls.target.set(0, 1.4, 0);
    this.controls.enableDamping = false;
    // Arrow keys pan the 3D view when the canvas has focus (it is made focusable for that).
    if (canvas.tabIndex < 0) canvas.tabIndex = 0;
    this.controls.listenToKeyEvents(canvas);
    this.controls.update();
    this.setMode(this.mode);
  }

  setMode(mode: ViewMode): void {
    this.mode = mode;
    this.controls.enabled = mode === '3d';
    // The 2D view takes no gestures, so a finger on it scrolls the page (a phone's canvas fills
    // half the screen); the 3D view orbits and zooms with it.
    const canvas = this.controls.domElement;
    if (canvas) canvas.style.touchAction = mode === '3d' ? 'none' : 'pan-y';
  }

  getMode(): ViewMode {
    return this.mode;
  }

  setTrails(on: boolean): void {
    this.showTrails = on;
    for (const t of this.trails) {
      t.buffer.clear();
      t.line.visible = on;
    }
  }

  /** Takes over `other`'s 3D camera (position and orbit target), so an export shows the same angle. */
  copyCameraFrom(other: SceneView): void {
    // A flat view (no WebGL) has no 3D camera: keep this view's default.
    if (!(other instanceof JugglerView)) return;
    this.perspective.position.copy(other.perspective.position);
    this.controls.target.copy(other.controls.target);
    this.controls.update();
  }

  /** Match the drawing buffer to the canvas's CSS size (call on resize). */
  resize(widthPx: number, heightPx: number): void {
    this.width = Math.max(1, Math.floor(widthPx));
    this.height = Math.max(1, Math.floor(heightPx));
    this.renderer.setSize(this.width, this.height, false);
    this.perspective.aspect = this.width / this.height;
    this.perspective.updateProjectionMatrix();
  }

  /** Draw one frame of `snap`; `colours[i]` is ball i's colour (0xRRGGBB). */
  render(snap: SceneSnapshot, colours: readonly number[]): void {
    this.updateTorso(snap);
    this.updateArms(snap);
    this.updateBalls(snap, colours);
    this.fit2d(snap);
    const camera = this.mode === '2d' ? this.ortho : this.perspective;
    this.renderer.render(this.scene, camera);
  }

  /**
   * Frees the GPU objects and the WebGL context itself: renderer.dispose() alone leaves the
   * context alive until garbage collection, and a page restarting a juggler (each attribute change
   * of <cascade-juggler>) would pile contexts up until the browser drops the oldest.
   */
  dispose(): void {
    this.controls.dispose();
    this.renderer.dispose();
    this.renderer.forceContextLoss();
    this.linkGeometry.dispose();
    this.jointGeometry.dispose();
    this.ballGeometry.dispose();
    this.bodyMaterial.dispose();
    this.torso?.geometry.dispose();
    for (const b of this.balls) (b.material as THREE.Material).dispose();
    for (const t of this.trails) {
      t.line.geometry.dispose();
      (t.line.material as THREE.Material).dispose();
    }
  }

  private updateTorso(snap: SceneSnapshot): void {
    const key = Array.from(snap.torso, (v) => v.toFixed(3)).join(',');
    if (key !== this.torsoKey && snap.torso.length >= 6) {
      this.torsoKey = key;
      if (this.torso) {
        this.scene.remove(this.torso);
        this.torso.geometry.dispose();
      }
      const shape = new THREE.Shape();
      shape.moveTo(snap.torso[0], snap.torso[1]);
      for (let i = 2; i + 1 < snap.torso.length; i += 2)
        shape.lineTo(snap.torso[i], snap.torso[i + 1]);
      shape.closePath();
      // The physics is planar; for drawing, the torso sits just behind the plane of the arms and
      // balls (z = 0) so balls crossing in front of the body stay visible in the front view.
      const geometry = new THREE.ExtrudeGeometry(shape, {
        depth: TORSO_DEPTH_M,
        bevelEnabled: false,
      });
      geometry.translate(0, 0, -TORSO_DEPTH_M - TORSO_GAP_M);
      this.torso = new THREE.Mesh(geometry, this.bodyMaterial);
      this.scene.add(this.torso);
    }
    this.head.position.set(
      snap.headCentre[0],
      snap.headCentre[1],
      -TORSO_GAP_M - TORSO_DEPTH_M / 2,
    );
    this.head.scale.setScalar(snap.headRadiusM);
  }

  private updateArms(snap: SceneSnapshot): void {
    const perArm = snap.armPointsPerArm;
    const linkCount = 2 * Math.max(0, perArm - 1);
    const jointCount = 2 * perArm;
    while (this.links.length < linkCount) {
      const m = new THREE.Mesh(this.linkGeometry, this.bodyMaterial);
      this.links.push(m);
      this.scene.add(m);
    }
    while (this.joints.length < jointCount) {
      const m = new THREE.Mesh(this.jointGeometry, this.bodyMaterial);
      m.scale.setScalar(ARM_RADIUS_M * 1.25);
      this.joints.push(m);
      this.scene.add(m);
    }
    const a = new THREE.Vector3();
    const b = new THREE.Vector3();
    const up = new THREE.Vector3(0, 1, 0);
    let link = 0;
    for (let arm = 0; arm < 2; arm++) {
      for (let p = 0; p < perArm; p++) {
        const i = (arm * perArm + p) * 2;
        this.joints[arm * perArm + p].position.set(snap.armPoints[i], snap.armPoints[i + 1], 0);
        if (p + 1 < perArm) {
          a.set(snap.armPoints[i], snap.armPoints[i + 1], 0);
          b.set(snap.armPoints[i + 2], snap.armPoints[i + 3], 0);
          const mesh = this.links[link++];
          const length = a.distanceTo(b);
          mesh.position.copy(a).add(b).multiplyScalar(0.5);
          mesh.scale.set(ARM_RADIUS_M, Math.max(length, 1e-4), ARM_RADIUS_M);
          if (length > 1e-6) mesh.quaternion.setFromUnitVectors(up, b.sub(a).divideScalar(length));
        }
      }
    }
  }

  private updateBalls(snap: SceneSnapshot, colours: readonly number[]): void {
    while (this.balls.length < snap.ballCount) {
      const mesh = new THREE.Mesh(this.ballGeometry, new THREE.MeshStandardMaterial());
      this.balls.push(mesh);
      this.scene.add(mesh);
      const geometry = new THREE.BufferGeometry();
      const buffer = new TrailBuffer(TRAIL_POINTS);
      geometry.setAttribute('position', new THREE.BufferAttribute(buffer.positions, 3));
      const line = new THREE.Line(
        geometry,
        new THREE.LineBasicMaterial({ transparent: true, opacity: 0.6 }),
      );
      line.frustumCulled = false;
      line.visible = this.showTrails;
      this.trails.push({ line, buffer });
      this.scene.add(line);
    }
    for (let i = 0; i < this.balls.length; i++) {
      const mesh = this.balls[i];
      const trail = this.trails[i];
      const present = i < snap.ballCount && snap.ballState[i] !== BALL_STORED;
      mesh.visible = present;
      trail.line.visible = present && this.showTrails;
      if (!present) {
        trail.buffer.clear();
        continue;
      }
      const x = snap.balls[i * 4];
      const y = snap.balls[i * 4 + 1];
      mesh.position.set(x, y, 0);
      mesh.scale.setScalar(snap.ballRadiusM);
      const colour =
        snap.ballState[i] === BALL_DROPPED ? DROPPED_COLOUR : (colours[i] ?? FALLBACK_BALL_COLOUR);
      (mesh.material as THREE.MeshStandardMaterial).color.setHex(colour);
      if (this.showTrails) {
        trail.buffer.push(x, y, 0);
        const geometry = trail.line.geometry;
        (geometry.getAttribute('position') as THREE.BufferAttribute).needsUpdate = true;
        geometry.setDrawRange(0, trail.buffer.length);
        (trail.line.material as THREE.LineBasicMaterial).color.setHex(colour);
      }
    }
  }

  /** Keep the whole juggler and every airborne ball in the orthographic view, metres. */
  private fit2d(snap: SceneSnapshot): void {
    const b = this.frontFrame.update(snap, this.width, this.height);
    this.ortho.left = b.left;
    this.ortho.right = b.right;
    this.ortho.top = b.top;
    this.ortho.bottom = b.bottom;
    this.ortho.updateProjectionMatrix();
  }
}
