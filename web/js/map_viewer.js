// A PNG map shown with pan and zoom from the gateway's tiles (GET /api/blobs/ID/tiles): only
// the tiles in view are fetched, at the level that matches the zoom, so a 20 000 × 20 000 map
// is never sent whole.

export class MapViewer {
  constructor(canvas, levelLabel) {
    this.canvas = canvas;
    this.context = canvas.getContext('2d');
    this.levelLabel = levelLabel;
    this.tiles = new Map();
    this.info = null;
    this.scale = 1;  // screen pixels per image pixel
    this.x = 0;      // image pixel at the canvas's left edge
    this.y = 0;
    this.wire();
  }

  async open(blobId) {
    const response = await fetch(`/api/blobs/${blobId}/tiles`, { credentials: 'same-origin' });
    const info = await response.json();
    if (!response.ok) throw new Error(info.error || `HTTP ${response.status}`);
    this.blobId = blobId;
    this.info = info;
    this.tiles.clear();
    this.fit();
  }

  fit() {
    const { width, height } = this.info;
    this.scale = Math.min(this.canvas.width / width, this.canvas.height / height);
    this.x = (width - this.canvas.width / this.scale) / 2;
    this.y = (height - this.canvas.height / this.scale) / 2;
    this.draw();
  }

  // Zooms by `factor` keeping the image point under canvas pixel (cx, cy) in place.
  zoom(factor, cx = this.canvas.width / 2, cy = this.canvas.height / 2) {
    const ix = this.x + cx / this.scale;
    const iy = this.y + cy / this.scale;
    this.scale = Math.min(16, Math.max(1e-4, this.scale * factor));
    this.x = ix - cx / this.scale;
    this.y = iy - cy / this.scale;
    this.draw();
  }

  level() {
    // The coarsest level still at least as sharp as the screen.
    const wanted = Math.floor(Math.log2(1 / this.scale));
    return Math.max(0, Math.min(this.info.levels - 1, wanted));
  }

  tile(level, tx, ty) {
    const key = `${level}/${tx}/${ty}`;
    let image = this.tiles.get(key);
    if (!image) {
      image = new Image();
      image.onload = () => this.draw();
      image.src = `/api/blobs/${this.blobId}/tiles/${key}.png`;
      this.tiles.set(key, image);
    }
    return image;
  }

  draw() {
    if (!this.info) return;
    const { context, canvas, info } = this;
    context.clearRect(0, 0, canvas.width, canvas.height);
    const level = this.level();
    const factor = 2 ** level;  // image pixels per pixel of this level
    const span = info.tile_size * factor;
    const columns = Math.ceil(info.width / span);
    const rows = Math.ceil(info.height / span);
    const first = [Math.max(0, Math.floor(this.x / span)), Math.max(0, Math.floor(this.y / span))];
    const last = [Math.min(columns - 1, Math.floor((this.x + canvas.width / this.scale) / span)),
                  Math.min(rows - 1, Math.floor((this.y + canvas.height / this.scale) / span))];
    context.imageSmoothingEnabled = this.scale < 1 / factor;
    for (let ty = first[1]; ty <= last[1]; ty++) {
      for (let tx = first[0]; tx <= last[0]; tx++) {
        const image = this.tile(level, tx, ty);
        if (!image.complete || image.naturalWidth === 0) continue;
        context.drawImage(image, (tx * span - this.x) * this.scale, (ty * span - this.y) * this.scale,
                          image.naturalWidth * factor * this.scale,
                          image.naturalHeight * factor * this.scale);
      }
    }
    this.canvas.dataset.level = String(level);
    this.canvas.dataset.scale = this.scale.toFixed(4);
    this.levelLabel.textContent = `level ${level} of ${info.levels - 1} (${info.width} × ${info.height} px), ` +
        `zoom ${(this.scale * 100).toFixed(0)} %`;
  }

  wire() {
    const canvas = this.canvas;
    canvas.addEventListener('wheel', (event) => {
      event.preventDefault();
      const box = canvas.getBoundingClientRect();
      this.zoom(event.deltaY < 0 ? 1.25 : 0.8, event.clientX - box.left, event.clientY - box.top);
    }, { passive: false });
    let drag = null;
    canvas.addEventListener('pointerdown', (event) => {
      drag = { x: event.clientX, y: event.clientY };
      canvas.setPointerCapture(event.pointerId);
    });
    canvas.addEventListener('pointermove', (event) => {
      if (!drag || !this.info) return;
      this.x -= (event.clientX - drag.x) / this.scale;
      this.y -= (event.clientY - drag.y) / this.scale;
      drag = { x: event.clientX, y: event.clientY };
      this.draw();
    });
    canvas.addEventListener('pointerup', () => { drag = null; });
  }
}
