// The jobs page: a live list (GET /api/jobs, then the server-sent events of /api/events, the
// same events as JobService.Watch) with progress bars, cancel, retry, the dependency chain and
// each job's detail; and the submit form generated from the kinds' params.
import { api, element, formatBytes } from './api.js';
import { paramsForm, refreshSurveys } from './params_form.js';

const jobs = new Map();
const history = new Map();  // job id -> progress lines seen on this page (its log)
let events = null;
let surveyFilter = '';
let selected = '';

const isFinal = (state) => ['SUCCEEDED', 'FAILED', 'CANCELLED'].includes(state);

function progressText(job) {
  if (job.state === 'QUEUED') return job.waiting || 'queued';
  if (isFinal(job.state)) return job.state.toLowerCase();
  const p = job.progress || {};
  return `${p.stage || ''} ${Math.round((p.fraction || 0) * 100)} % ${p.message || ''}`;
}

function action(label, path) {
  return element('button', {
    type: 'button', class: 'operator-only', text: label,
    onclick: async () => {
      try {
        await api(path, { method: 'POST' });
      } catch (e) {
        alert(e.message);
      }
    },
  });
}

function row(job) {
  const progress = element('progress', { max: '1' });
  progress.value = job.state === 'SUCCEEDED' ? 1 : (job.progress?.fraction || 0);
  const actions = element('td');
  if (!isFinal(job.state)) actions.append(action('Cancel', `/api/jobs/${job.id}/cancel`));
  if (job.state === 'FAILED' || job.state === 'CANCELLED') {
    actions.append(action('Retry', `/api/jobs/${job.id}/retry`));
  }
  return element('tr', { 'data-job': job.id, 'data-kind': job.kind, 'data-state': job.state },
    element('td', {}, element('a', { href: `#jobs/${surveyFilter}/${job.id}`, text: job.id })),
    element('td', { text: job.kind }),
    element('td', {}, job.survey_id
      ? element('a', { href: `#results/${job.survey_id}`, text: job.survey_id }) : ''),
    element('td', { class: `state-${job.state}`, text: job.state }),
    element('td', {}, progress, element('span', { class: 'stage', text: ` ${progressText(job)}` })),
    element('td', { text: (job.depends_on || []).join(' → ') }),
    actions);
}

function render() {
  const shown = [...jobs.values()]
      .filter((job) => !surveyFilter || job.survey_id === surveyFilter || job.kind === 'ingest')
      .sort((a, b) => (a.id < b.id ? 1 : -1));
  document.querySelector('#job-table tbody').replaceChildren(...shown.map(row));
  if (selected && jobs.has(selected)) showDetail(jobs.get(selected));
}

function remember(job) {
  jobs.set(job.id, job);
  const lines = history.get(job.id) || [];
  const line = `${job.state} ${progressText(job)}`;
  if (lines[lines.length - 1] !== line) lines.push(line);
  history.set(job.id, lines);
}

function showDetail(job) {
  const section = document.getElementById('job-detail');
  section.hidden = false;
  document.getElementById('job-detail-title').textContent = `${job.kind} job ${job.id}`;
  const fields = [
    ['State', job.state], ['Attempt', `${job.attempt} of ${job.max_attempts}`],
    ['Survey', job.survey_id], ['Depends on', (job.depends_on || []).join(', ')],
    ['Waiting', job.waiting], ['Error', job.error],
    ['Where', job.error_detail?.field || job.error_detail?.file || ''],
    ['Params', JSON.stringify(job.params || {}, null, 1)],
  ].filter(([, value]) => value);
  document.getElementById('job-detail-fields').replaceChildren(...fields.flatMap(([name, value]) =>
    [element('dt', { text: name }), element('dd', { text: value })]));
  const log = element('pre', { class: 'log', text: (history.get(job.id) || []).join('\n') });
  document.getElementById('job-detail-results').replaceChildren(
    ...(job.results || []).map((result) => element('li', {},
      element('a', { href: `/api/blobs/${result.blob_id}/content`, download: result.name,
                     text: result.name }),
      ` ${formatBytes(Number(result.size_bytes))}`)),
    element('li', {}, 'Log of this page: ', log));
}

async function load() {
  const { jobs: list } = await api('/api/jobs?page_size=200');
  for (const job of list) remember(job);
  render();
}

export function startJobs() {
  if (events) return;
  events = new EventSource('/api/events');
  // Subscribed before the stream opened: loading the list now misses no change in between.
  events.addEventListener('open', () => load().catch(console.error));
  events.addEventListener('job', (message) => {
    const { job } = JSON.parse(message.data);
    remember(job);
    render();
  });
  events.addEventListener('error', () => {
    // The browser reconnects by itself; the list is reloaded on the next open.
  });
}

export function stopJobs() {
  if (events) events.close();
  events = null;
}

let formBuilt = false;
export async function showJobs(session, argument = '') {
  const [filter, jobId] = argument.split('/').map((part) => decodeURIComponent(part || ''));
  // #jobs/ID of a job (it starts with 'j') selects it; #jobs/SURVEY filters by survey.
  surveyFilter = filter && !filter.startsWith('j') ? filter : '';
  selected = jobId || (filter && filter.startsWith('j') ? filter : '');
  if (!selected) document.getElementById('job-detail').hidden = true;
  startJobs();
  render();
  if (session.role === 'operator') {
    if (!formBuilt) {
      formBuilt = true;
      await paramsForm();
    }
    await refreshSurveys();
  }
  if (selected) {
    remember(await api(`/api/jobs/${selected}`));
    render();
  }
}
