// Reads an E57 file with web-e57 (the Rust `e57` crate built to WebAssembly), an implementation
// independent of ours, and prints one line per point cloud:
//
//   cloud <index> <points> <min x> <min y> <min z> <max x> <max y> <max z> <red sum> <green sum> <blue sum>
//
// Coordinates are in the world frame (the crate applies each scan's pose); colour sums are of
// the 0-255 values, 0 for clouds without colour. Usage: node validate_with_web_e57.mjs FILE.e57
import { readFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const pkg = join(here, "web-e57", "node_modules", "web-e57");
const glue = await import(pathToFileURL(join(pkg, "e57_bg.js")).href);
// The package's entry point imports the .wasm as an ES module, which Node 20 cannot do without
// a flag: instantiate it by hand, with the JS glue as its import object.
const wasm = new WebAssembly.Instance(new WebAssembly.Module(readFileSync(join(pkg, "e57_bg.wasm"))), {
  "./e57_bg.js": glue,
});
glue.__wbg_set_wasm(wasm.exports);

const file = new Uint8Array(readFileSync(process.argv[2]));
// JSON gives the points of each cloud apart; XYZ gives the colours, all clouds one after another.
const clouds = JSON.parse(glue.convertE57(file, "JSON"));
const lines = glue.convertE57(file, "XYZ").split("\n").filter((line) => line.length > 0);
let line = 0;
clouds.forEach((points, index) => {
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  const colour = [0, 0, 0];
  for (const p of points) {
    [p.x, p.y, p.z].forEach((v, k) => {
      min[k] = Math.min(min[k], v);
      max[k] = Math.max(max[k], v);
    });
    const fields = lines[line++].split(" ");
    if (fields.length >= 6) for (let k = 0; k < 3; ++k) colour[k] += Number(fields[3 + k]);
  }
  const box = points.length > 0 ? [...min, ...max] : [0, 0, 0, 0, 0, 0];
  console.log(["cloud", index, points.length, ...box.map((v) => v.toPrecision(17)), ...colour].join(" "));
});
