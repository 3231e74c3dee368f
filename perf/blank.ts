// The baseline of `npm run perf`: a bare three.js scene, full window, redrawn every frame.
import { Mesh, MeshBasicMaterial, OrthographicCamera, PlaneGeometry, Scene, WebGLRenderer } from 'three';

const renderer = new WebGLRenderer({ antialias: false });
renderer.setPixelRatio(Math.min(2, window.devicePixelRatio));
renderer.setSize(window.innerWidth, window.innerHeight);
document.body.append(renderer.domElement);
const scene = new Scene();
const camera = new OrthographicCamera(-1, 1, 1, -1, -1, 1);
const quad = new Mesh(new PlaneGeometry(0.2, 0.2), new MeshBasicMaterial({ color: 0x0072b2 }));
scene.add(quad);
const frame = (t: number): void => {
  quad.rotation.z = t / 1000;
  renderer.render(scene, camera);
  requestAnimationFrame(frame);
};
requestAnimationFrame(frame);
