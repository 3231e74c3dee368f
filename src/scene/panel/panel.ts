import {
  Color,
  type Object3D,
  OrthographicCamera,
  PerspectiveCamera,
  Scene,
  Vector3,
  type WebGLRenderer,
} from 'three';
import type { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { FrameRect } from './frame-rect';
import { orbitCamera, type Orbit } from './orbit';
import type { PanelOptions } from './options';
import { disposeScene } from '../render/dispose-scene';
import { clientToWorld, fitBounds, naturalAspect, worldToBox, worldToBoxInto, type Bounds2 } from './mapping';
import { surface } from '../theme';
import { setViewportUniforms } from './viewport';
import { drawIntoOnePixel } from '../render/warm';
import './panel.css';

export type { Bounds2 } from './mapping';
export type { PanelOptions } from './options';

/**
 * One drawing area of a slide: an HTML box in the slide's layout (caption, overlay for handles
 * and labels) whose pixels are drawn by the shared renderer through a scissored viewport.
 */
export class Panel {
  readonly el: HTMLElement;
  readonly view: HTMLElement;
  readonly overlay: HTMLElement;
  readonly scene = new Scene();
  readonly camera: OrthographicCamera | PerspectiveCamera;
  readonly kind: '2d' | '3d';
  readonly flat: boolean;
  /** A 3-D panel's orbit: its target and update() at once, its controls a moment later (orbit.ts loads them on demand). */
  readonly orbit: Orbit | null = null;
  get controls(): OrbitControls | null {
    return this.orbit?.controls ?? null;
  }
  private bounds: Bounds2;
  private readonly aspect: 'equal' | 'stretch';
  private readonly layoutListeners = new Set<() => void>();
  /** What lives on this panel's overlay (handles): given back with the panel. */
  private readonly owned = new Set<{ dispose(): void }>();
  private readonly resizeObserver: ResizeObserver;
  private readonly alt: HTMLElement;
  private readonly caption: HTMLElement | null;
  private readonly background = new Color();
  private readonly screen: FrameRect;
  /** The box's layout (CSS px, before reveal's scale), kept by the resize observer. */
  private layout = { left: 0, top: 0, outerWidth: 1, outerHeight: 1, width: 1, height: 1 };
  /** The drawing area on screen (screenRect), rewritten in place, and the border box it was computed from. */
  private readonly inner = new DOMRect();
  private innerOf: DOMRect | null = null;
  /** The text alternative last written (describe), compared without reading the DOM. */
  private described: string | null = null;
  /** World rectangle currently shown (2-D), after the aspect fit. */
  shown: Bounds2;

  constructor(
    parent: HTMLElement,
    opts: PanelOptions,
    /** Ask the stage for a redraw. */
    readonly invalidate: () => void,
    /**
     * Run `fn` at the start of the next frame, once however often it is asked for under the same
     * key (a drag's moves): input then writes the DOM after the frame has read its boxes.
     */
    readonly defer: (key: object, fn: () => void) => void = (_k, fn) => fn(),
  ) {
    this.kind = opts.kind ?? '2d';
    this.flat = this.kind === '2d' && !!opts.flat;
    this.bounds = opts.bounds ?? { x: [-1, 1], y: [-1, 1] };
    this.shown = this.bounds;
    this.aspect = opts.aspect ?? 'equal';
    this.el = document.createElement('figure');
    this.el.className = `panel panel-${this.kind}${opts.className ? ' ' + opts.className : ''}`;
    this.view = document.createElement('div');
    this.view.className = 'panel-view';
    this.view.setAttribute('data-prevent-swipe', '');
    // The box's shape where the layout sizes it from its width (a reflowed slide: `aspect-ratio`).
    this.view.style.setProperty('--panel-aspect', String(naturalAspect(this.kind, this.aspect, this.bounds)));
    // A named group, not an img: an img's children are hidden, and the handles inside must be reachable.
    this.view.setAttribute('role', 'group');
    this.alt = document.createElement('span');
    this.alt.className = 'sr-only panel-alt';
    this.overlay = document.createElement('div');
    this.overlay.className = 'panel-overlay';
    this.view.append(this.overlay);
    this.el.append(this.view, this.alt);
    this.screen = new FrameRect(this.view);
    if (opts.caption) {
      this.caption = document.createElement('figcaption');
      this.caption.textContent = opts.caption;
      this.el.append(this.caption);
    } else this.caption = null;
    parent.append(this.el);
    this.describe(opts.description ?? opts.caption ?? 'demo');
    this.background.set(surface().panel);

    if (this.kind === '3d') {
      const orbit = orbitCamera(this.view, opts, () => {
        this.emitLayout();
        invalidate();
      });
      this.camera = orbit.camera;
      this.orbit = orbit;
    } else {
      this.camera = new OrthographicCamera(-1, 1, 1, -1, -10, 10);
    }
    this.resizeObserver = new ResizeObserver(() => this.fit());
    this.resizeObserver.observe(this.view);
    this.fit();
  }

  /** The text alternative of the drawing; slides keep it in step with what is shown. */
  describe(text: string): void {
    if (this.described === text) return;
    this.described = text;
    this.alt.textContent = text;
    this.view.setAttribute('aria-label', text);
  }

  setCaption(text: string): void {
    if (this.caption && this.caption.textContent !== text) this.caption.textContent = text;
  }

  add(...objects: Object3D[]): void {
    this.scene.add(...objects);
    this.cold = true;
    this.invalidate();
  }

  /** Objects were added since the last warm-up draw. */
  private cold = true;

  /**
   * Draw every object once, shown or not, empty or not, into one pixel, before the panel's first
   * real frame. Without a GPU the first draw of each program builds its pipeline (SwiftShader's
   * JIT, 30-50 ms); a part that is hidden or empty until the student grabs a point (local-vs-global's
   * moved dots) would otherwise build it in the first frame of the drag, a visible hitch. Done at
   * mount, it is hidden in the slide change. The caller clears the pixel afterwards.
   */
  warm(renderer: WebGLRenderer, force = false): void {
    if (!this.cold && !force) return;
    this.cold = false;
    drawIntoOnePixel(renderer, this.scene, this.camera);
  }

  /** Dispose `part` with the panel (a handle on its overlay); returns a way to let go of it earlier. */
  own(part: { dispose(): void }): () => void {
    this.owned.add(part);
    return () => this.owned.delete(part);
  }

  /** Called when the world-to-box mapping changes (resize, orbit): reposition overlays. */
  onLayout(cb: () => void): () => void {
    this.layoutListeners.add(cb);
    return () => this.layoutListeners.delete(cb);
  }

  private emitLayout(): void {
    for (const cb of this.layoutListeners) cb();
  }

  /** New world bounds (2-D): a plot whose axis ranges itself. Refits and tells the layout listeners. */
  setBounds(b: Bounds2): void {
    this.bounds = b;
    this.fit();
  }

  /** Recompute the camera from the box's layout size (untransformed, so reveal's scale is moot). */
  fit(): void {
    const w = Math.max(1, this.view.clientWidth);
    const h = Math.max(1, this.view.clientHeight);
    const v = this.view;
    this.layout = {
      left: v.clientLeft,
      top: v.clientTop,
      outerWidth: Math.max(1, v.offsetWidth),
      outerHeight: Math.max(1, v.offsetHeight),
      width: w,
      height: h,
    };
    if (this.camera instanceof PerspectiveCamera) {
      this.camera.aspect = w / h;
      this.camera.updateProjectionMatrix();
    } else {
      this.shown = fitBounds(this.bounds, w, h, this.aspect);
      const { x, y } = this.shown;
      Object.assign(this.camera, { left: x[0], right: x[1], top: y[1], bottom: y[0] });
      this.camera.updateProjectionMatrix();
    }
    this.emitLayout();
    this.invalidate();
  }

  /**
   * The drawing area on screen, inside the box's border (getBoundingClientRect, so it includes
   * reveal's scale), read once a frame: the area the camera is fitted to and the overlay covers.
   * The same DOMRect every time, updated in place: read its numbers, do not keep it.
   */
  screenRect(): DOMRect {
    const outer = this.screen.get();
    if (this.innerOf !== outer) {
      const l = this.layout;
      const sx = outer.width / l.outerWidth;
      const sy = outer.height / l.outerHeight;
      const r = this.inner; // one object for the panel's life: the stage keeps the numbers it drew with
      r.x = outer.left + l.left * sx;
      r.y = outer.top + l.top * sy;
      r.width = l.width * sx;
      r.height = l.height * sy;
      this.innerOf = outer;
    }
    return this.inner;
  }

  /** The drawing area's layout size (CSS px, before reveal's scale), as last observed. */
  layoutSize(): { width: number; height: number } {
    return { width: this.layout.width, height: this.layout.height };
  }

  /** Pixels per world unit along x (2-D), in the box's layout pixels. */
  pixelsPerUnit(): number {
    return this.layout.width / (this.shown.x[1] - this.shown.x[0]);
  }

  /** World point → position in the box as fractions (0..1 from left, 0..1 from top). */
  toBox(p: readonly number[]): [number, number] {
    if (this.kind === '2d') return worldToBox(this.shown, p);
    this.camera.updateMatrixWorld(); // before the first render the camera's world matrix is stale
    const v = tmp.set(p[0] ?? 0, p[1] ?? 0, p[2] ?? 0).project(this.camera);
    return [(v.x + 1) / 2, (1 - v.y) / 2];
  }

  /** toBox of a point given as a vector, written into `out` (fx, fy): no allocation, for drawing every frame. */
  toBoxInto(p: Readonly<Vector3>, out: Float64Array): Float64Array {
    if (this.kind === '2d') return worldToBoxInto(this.shown, p.x, p.y, out);
    this.camera.updateMatrixWorld();
    const v = tmp.copy(p).project(this.camera);
    out[0] = (v.x + 1) / 2;
    out[1] = (1 - v.y) / 2;
    return out;
  }

  /**
   * A pointer position → world point. 2-D: exact inverse of toBox. 3-D: on the plane facing the
   * camera through `depthOf` (the dragged point), so a drag moves the point parallel to the screen.
   * Uses the box on screen, which includes reveal's CSS scale, so picking is right at any size.
   */
  fromClient(clientX: number, clientY: number, depthOf?: readonly number[]): number[] {
    const r = this.screenRect();
    if (this.kind === '2d') return clientToWorld(this.shown, r, clientX, clientY);
    const fx = (clientX - r.left) / Math.max(1, r.width);
    const fy = (clientY - r.top) / Math.max(1, r.height);
    const d = depthOf ?? [0, 0, 0];
    this.camera.updateMatrixWorld();
    const ndcZ = tmp.set(d[0] ?? 0, d[1] ?? 0, d[2] ?? 0).project(this.camera).z;
    const v = tmp.set(fx * 2 - 1, 1 - fy * 2, ndcZ).unproject(this.camera);
    return [v.x, v.y, v.z];
  }

  /** Draw into the given canvas rectangle (CSS px, origin bottom-left as GL has it). */
  drawAt(renderer: WebGLRenderer, left: number, bottom: number, width: number, height: number): void {
    renderer.setViewport(left, bottom, width, height);
    renderer.setScissor(left, bottom, width, height);
    renderer.setScissorTest(true);
    renderer.setClearColor(this.background, 1);
    renderer.clear(true, true, false);
    setViewportUniforms(width, height, renderer.getPixelRatio());
    renderer.render(this.scene, this.camera);
  }

  /** Refresh colours after a theme change. */
  retheme(): void {
    this.background.set(surface().panel);
  }

  dispose(keepDom = false): void {
    this.resizeObserver.disconnect();
    this.orbit?.dispose();
    for (const part of this.owned) part.dispose();
    this.owned.clear();
    disposeScene(this.scene);
    this.layoutListeners.clear();
    if (!keepDom) this.el.remove();
  }
}

const tmp = new Vector3();
