// The results page of a survey (GET /api/surveys/ID/results): every deliverable downloadable;
// maps (PNG) with pan and zoom from tiles, floor plans, stations and collision reports as SVG,
// JSON reports as tables.
import { api, element, formatBytes } from './api.js';
import { MapViewer } from './map_viewer.js';
import { PlanView } from './plan_view.js';
import { reportTables } from './report_table.js';

let mapViewer = null;
let planView = null;
let results = [];

const contentUrl = (result) => `/api/blobs/${result.blob_id}/content`;

async function json(result) {
  const response = await fetch(contentUrl(result), { credentials: 'same-origin' });
  if (!response.ok) throw new Error(`${result.name}: HTTP ${response.status}`);
  return response.json();
}

// The newest result of that name, for the overlays of a plan.
const newest = (name) => results.filter((r) => r.name === name).at(-1);

function showOnly(view) {
  for (const id of ['map-view', 'plan-view', 'table-view']) {
    document.getElementById(id).hidden = id !== view;
  }
  document.getElementById('viewer').hidden = false;
}

async function view(result) {
  document.getElementById('viewer-title').textContent = `${result.name} (${result.kind} job ${result.job_id})`;
  if (result.media_type === 'image/png') {
    showOnly('map-view');
    mapViewer ||= new MapViewer(document.getElementById('map-canvas'), document.getElementById('map-level'));
    await mapViewer.open(result.blob_id);
    return;
  }
  // A layout's paths each have their own <path>.collisions.json.
  const collisions = result.name.endsWith('collisions.json');
  if (collisions || ['floorplan.json', 'stations.json'].includes(result.name)) {
    showOnly('plan-view');
    planView ||= new PlanView(document.getElementById('plan-svg'), document.getElementById('plan-layers'),
                              document.getElementById('plan-events'));
    const plan = newest('floorplan.json');
    planView.show({
      plan: plan ? await json(plan) : null,
      stations: result.name === 'stations.json' ? await json(result) : null,
      collisions: collisions ? await json(result) : null,
    });
    return;
  }
  showOnly('table-view');
  document.getElementById('table-view').replaceChildren(...reportTables(await json(result)));
}

const viewable = (result) => result.media_type === 'image/png' || result.name.endsWith('.json');

let wired = false;
export async function showResults(surveyId) {
  if (!wired) {
    wired = true;
    document.getElementById('zoom-in').addEventListener('click', () => mapViewer?.zoom(2));
    document.getElementById('zoom-out').addEventListener('click', () => mapViewer?.zoom(0.5));
    document.getElementById('zoom-fit').addEventListener('click', () => mapViewer?.fit());
  }
  document.getElementById('results-survey').textContent = surveyId;
  document.getElementById('viewer').hidden = true;
  ({ results } = await api(`/api/surveys/${encodeURIComponent(surveyId)}/results`));
  document.querySelector('#result-table tbody').replaceChildren(...results.map((result) =>
    element('tr', { 'data-result': result.name },
      element('td', {}, element('a', { href: `#jobs//${result.job_id}`, text: result.job_id })),
      element('td', { text: result.kind }),
      element('td', { text: result.name }),
      element('td', { class: 'num', text: formatBytes(Number(result.size_bytes)) }),
      element('td', {},
        element('a', { href: contentUrl(result), download: result.name, class: 'download', text: 'Download' }),
        viewable(result) ? ' ' : '',
        viewable(result) ? element('button', {
          type: 'button', class: 'view', text: 'View',
          onclick: () => view(result).catch((e) => alert(e.message)),
        }) : ''))));
}
