import { Vector2 } from 'three';

/**
 * The viewport of the panel being drawn, shared by reference with every line and dot material:
 * the panel sets it once before drawing, and all screen-space widths follow.
 */
export const viewportUniforms = {
  resolution: { value: new Vector2(1, 1) },
  pixelRatio: { value: 1 },
};

export function setViewportUniforms(widthCss: number, heightCss: number, pixelRatio: number): void {
  viewportUniforms.resolution.value.set(
    Math.max(1, widthCss * pixelRatio),
    Math.max(1, heightCss * pixelRatio),
  );
  viewportUniforms.pixelRatio.value = pixelRatio;
}
