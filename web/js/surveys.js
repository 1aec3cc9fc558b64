// The surveys page: the list (scans, points, extent), and the upload form that sends files in
// resumable chunks and then runs the whole pipeline on them in one step (POST /api/pipeline).
import { api, element, formatBytes } from './api.js';
import { uploadFile } from './upload.js';

let files = [];

function extent(bounds) {
  if (!bounds || !bounds.min || !bounds.max) return '';
  const d = (axis) => (bounds.max[axis] - bounds.min[axis]).toFixed(1);
  return `${d('x')} × ${d('y')} × ${d('z')}`;
}

// A top view of the survey: the coarsest tile of its newest height map, once a ground job made
// one (a single small PNG, whatever the map's size).
async function thumbnail(surveyId, cell) {
  const { results } = await api(`/api/surveys/${encodeURIComponent(surveyId)}/results`);
  const map = results.filter((result) => result.name === 'height_map.png').at(-1);
  if (!map) return;
  const { levels } = await api(`/api/blobs/${map.blob_id}/tiles`);
  cell.append(element('img', { class: 'thumbnail', alt: `top view of ${surveyId}`,
                               src: `/api/blobs/${map.blob_id}/tiles/${levels - 1}/0/0.png` }));
}

async function listSurveys() {
  const { surveys } = await api('/api/surveys');
  const body = document.querySelector('#survey-table tbody');
  const thumbnails = surveys.map(() => element('td'));
  body.replaceChildren(...surveys.map((survey, i) => element('tr', { 'data-survey': survey.id },
    thumbnails[i],
    element('td', {}, element('a', { href: `#results/${survey.id}`, text: survey.id })),
    element('td', { text: survey.name }),
    element('td', { class: 'num', text: survey.scan_count }),
    element('td', { class: 'num', text: Number(survey.point_count).toLocaleString('en') }),
    element('td', { text: extent(survey.bounds) }),
    element('td', { text: new Date(Number(survey.created_ms)).toLocaleString() }),
    element('td', { class: 'warnings', text: (survey.warnings || []).join('\n') }))));
  surveys.forEach((survey, i) => thumbnail(survey.id, thumbnails[i]).catch(() => {}));
}

function showFiles() {
  document.getElementById('upload-list').replaceChildren(...files.map((file, i) =>
    element('li', { 'data-file': i },
      `${file.name} (${formatBytes(file.size)}) `,
      element('progress', { max: '1', value: '0' }),
      element('span', { class: 'upload-note' }))));
}

function report(i, phase, fraction, note) {
  const item = document.querySelector(`#upload-list li[data-file="${i}"]`);
  if (!item) return;
  const bar = item.querySelector('progress');
  bar.value = phase === 'hashing' ? 0 : fraction;
  bar.dataset.phase = phase;
  item.querySelector('.upload-note').textContent =
      ` ${phase} ${Math.round(fraction * 100)} % ${note || ''}`;
}

function heights() {
  const text = document.getElementById('pipeline-heights').value.trim();
  return text ? text.split(',').map((h) => Number(h.trim())) : [];
}

async function uploadAndRun(event) {
  event.preventDefault();
  const error = document.getElementById('upload-error');
  error.textContent = '';
  if (files.length === 0) {
    error.textContent = 'Choose or drop the survey files first.';
    return;
  }
  const button = document.getElementById('upload-start');
  button.disabled = true;
  try {
    const blobs = [];
    for (let i = 0; i < files.length; i++) {
      let last = '';
      blobs.push(await uploadFile(files[i], (phase, f, note) => {
        last = note || last;
        report(i, phase, f, note);
      }));
      report(i, 'stored', 1, `as ${blobs[i].id} ${last}`);
    }
    const deliverables = [...document.querySelectorAll('input[name=deliverable]:checked')]
        .map((box) => box.value);
    const params = { floorplan: { height_limits: heights() } };
    if (deliverables.includes('collision')) {
      const [vehicle] = document.getElementById('pipeline-vehicle').files;
      const [path] = document.getElementById('pipeline-path').files;
      const [layout] = document.getElementById('pipeline-layout').files;
      if (layout) {
        params.collision = { layout: await layout.text() };
      } else if (vehicle && path) {
        params.collision = { vehicle: await vehicle.text(), path: await path.text() };
      } else {
        throw new Error('Choose the vehicle.json and path.json, or a layout.json, of the collision report.');
      }
    }
    const result = await api('/api/pipeline', {
      method: 'POST',
      json: {
        blob_ids: blobs.map((blob) => blob.id),
        name: document.getElementById('pipeline-name').value,
        deliverables,
        params,
      },
    });
    files = [];
    location.hash = `#jobs/${result.survey_id}`;
  } catch (e) {
    error.textContent = e.field ? `${e.field}: ${e.message}` : e.message;
  } finally {
    button.disabled = false;
  }
}

let wired = false;
function wire() {
  if (wired) return;
  wired = true;
  const zone = document.getElementById('drop-zone');
  zone.addEventListener('dragover', (e) => { e.preventDefault(); zone.classList.add('over'); });
  zone.addEventListener('dragleave', () => zone.classList.remove('over'));
  zone.addEventListener('drop', (e) => {
    e.preventDefault();
    zone.classList.remove('over');
    files = [...e.dataTransfer.files];
    showFiles();
  });
  document.getElementById('upload-files').addEventListener('change', (e) => {
    files = [...e.target.files];
    showFiles();
  });
  document.getElementById('upload-form').addEventListener('submit', uploadAndRun);
}

export async function showSurveys() {
  wire();
  await listSurveys();
}
