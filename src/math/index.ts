/** Public surface of the math layer: every formula of the lecture, pure TypeScript. */
export type { Curve, CurveLike, Matrix4, NumericArray, Point, Row4, SegmentLocation, Side } from './types';
export * from './checks';
export * from './matrix';
export * from './basis';
export * from './piecewise';
export * from './curves';
export * from './natural';
export * from './lagrange';
export * from './lagrange-curve';
export * from './linsolve';
export * from './sample';
export * from './gauss';
export * from './analysis';
