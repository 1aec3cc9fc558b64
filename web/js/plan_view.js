// The floor plan drawn as SVG from floorplan.json (one group per DXF layer, each switched on
// and off), with scan stations and their walking route (stations.json) and a collision report's
// path and events (collisions.json) over it; the events' list jumps to each. World metres, y up:
// drawn with y negated.
import { element } from './api.js';

const SVG = 'http://www.w3.org/2000/svg';
const kColours = ['#1b5e20', '#0d47a1', '#e65100', '#4a148c', '#006064', '#827717'];

function svg(tag, attributes = {}) {
  const node = document.createElementNS(SVG, tag);
  for (const [key, value] of Object.entries(attributes)) node.setAttribute(key, value);
  return node;
}

const pointsAttribute = (points) => points.map(([x, y]) => `${x},${-y}`).join(' ');

export class PlanView {
  constructor(svgElement, layersFieldset, eventsList) {
    this.svg = svgElement;
    this.layers = layersFieldset;
    this.events = eventsList;
    this.box = null;
    this.svg.addEventListener('wheel', (event) => {
      event.preventDefault();
      const r = this.svg.getBoundingClientRect();
      const fx = (event.clientX - r.left) / r.width;
      const fy = (event.clientY - r.top) / r.height;
      const f = event.deltaY < 0 ? 0.8 : 1.25;
      const [x, y, w, h] = this.box;
      this.setBox([x + fx * w * (1 - f), y + fy * h * (1 - f), w * f, h * f]);
    }, { passive: false });
  }

  setBox(box) {
    this.box = box;
    this.svg.setAttribute('viewBox', box.join(' '));
  }

  fit(points) {
    if (points.length === 0) return this.setBox([0, -10, 10, 10]);
    const xs = points.map((p) => p[0]);
    const ys = points.map((p) => -p[1]);
    const [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
    const margin = 0.05 * Math.max(x1 - x0, y1 - y0, 1);
    this.setBox([x0 - margin, y0 - margin, x1 - x0 + 2 * margin, y1 - y0 + 2 * margin]);
  }

  // `plan`: floorplan.json; `stations`: stations.json; `collisions`: collisions.json (each
  // optional).
  show({ plan, stations, collisions }) {
    this.svg.replaceChildren();
    this.layers.replaceChildren(element('legend', { text: 'Layers' }));
    this.events.replaceChildren();
    const all = [];
    (plan?.layers || []).forEach((layer, i) => {
      const colour = layer.name === 'STRUCTURAL' ? '#222' : kColours[i % kColours.length];
      const group = svg('g', { 'data-layer': layer.name, stroke: colour });
      for (const line of layer.polylines) {
        group.append(svg(line.closed ? 'polygon' : 'polyline', { points: pointsAttribute(line.points) }));
        all.push(...line.points);
      }
      this.svg.append(group);
      const box = element('input', { type: 'checkbox', 'data-layer': layer.name });
      box.checked = true;
      box.addEventListener('change', () => { group.style.display = box.checked ? '' : 'none'; });
      this.layers.append(element('label', {}, box,
        ` ${layer.name} (${layer.polylines.length} polylines)`));
    });
    if (stations?.stations?.length) {
      const route = stations.stations.map((s) => [s.x, s.y]);
      const group = svg('g', { 'data-layer': 'stations' });
      group.append(svg('polyline', { class: 'route', points: pointsAttribute(route) }));
      for (const s of stations.stations) {
        const dot = svg('circle', { class: 'station', cx: s.x, cy: -s.y, r: 0.3 });
        dot.append(svg('title'));
        dot.firstChild.textContent = `station ${s.order}`;
        group.append(dot);
      }
      this.svg.append(group);
      all.push(...route);
    }
    if (collisions) this.showCollisions(collisions, all);
    this.fit(all);
  }

  showCollisions(collisions, all) {
    const path = (collisions.poses || []).map((p) => [p.position[0], p.position[1]]);
    const group = svg('g', { 'data-layer': 'collisions' });
    group.append(svg('polyline', { class: 'route', points: pointsAttribute(path) }));
    all.push(...path);
    (collisions.events || []).forEach((event, i) => {
      const [x, y] = event.point;
      const dot = svg('circle', { class: 'event', cx: x, cy: -y, r: 0.15, 'data-event': i });
      group.append(dot);
      const what = event.zone || event.part || event.kind;
      this.events.append(element('li', {}, element('button', {
        type: 'button', text: `pose ${event.pose}: ${event.kind} ${what} at (${x.toFixed(2)}, ${y.toFixed(2)})`,
        onclick: () => {
          for (const other of group.querySelectorAll('.selected')) other.classList.remove('selected');
          dot.classList.add('selected');
          const [, , w, h] = this.box;
          const size = Math.min(w, h, 4);
          this.setBox([x - size / 2, -y - size / 2, size, size]);
        },
      })));
    });
    this.svg.append(group);
  }
}
