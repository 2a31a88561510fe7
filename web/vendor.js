// The browser libraries the page uses, bundled by `make ui` (esbuild, tree-shaken, minified)
// into service/multigrasp/service/ui/static/vendor/vendor.js: three.js, its OrbitControls,
// and fflate's unzip for .npz files. Versions: package.json, pinned by package-lock.json.
// Add a name here when app.js imports a new one, then run `make ui` and commit the bundle.
export {
  AmbientLight, ArrowHelper, AxesHelper, Box3, BoxGeometry, BufferAttribute, BufferGeometry, Color,
  DirectionalLight, EdgesGeometry, GridHelper, Group, LineBasicMaterial, LineSegments, Matrix4, Mesh,
  MeshStandardMaterial, PerspectiveCamera, Points, PointsMaterial, Raycaster, Scene, Vector2, Vector3,
  WebGLRenderer, REVISION,
} from 'three';
export { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
export { unzipSync } from 'fflate';
