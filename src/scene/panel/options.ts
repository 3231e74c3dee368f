import type { PerspectiveCamera } from 'three';
import type { Bounds2 } from './mapping';

/** How a slide asks for a panel (Stage.panel): its kind, caption, world bounds or camera. */
export interface PanelOptions {
  /** '2d': orthographic, for plots and plane curves; '3d': perspective with orbit controls. */
  kind?: '2d' | '3d';
  /** Caption under the panel, in the lecture's words ("Lagrange P8"). */
  caption?: string;
  /** 2-D: the world rectangle that must be visible. */
  bounds?: Bounds2;
  /** 2-D: 'equal' keeps circles round (grows the bounds to the box's aspect); 'stretch' fills. */
  aspect?: 'equal' | 'stretch';
  /** 3-D: share one camera between panels of a slide. */
  camera?: PerspectiveCamera;
  /** 3-D: where the camera looks and starts from. */
  target?: readonly [number, number, number];
  eye?: readonly [number, number, number];
  /** A text alternative for the drawing, kept current by the slide (panel.describe). */
  description?: string;
  className?: string;
  /**
   * Draw with Canvas 2D instead of the shared WebGL canvas: for a small, flat plot that sits far
   * from the slide's other panels. The WebGL canvas covers the box around its panels, and without
   * a GPU every pixel of it costs on every frame; such a plot would stretch the box over the gap.
   */
  flat?: boolean;
}
