// The submit form of the jobs page, generated from GET /api/kinds: one field per param of the
// chosen kind with its default, unit and doc. Values are checked by the gateway with the same
// parsing the job uses; a refusal marks the field it names.
import { api, element } from './api.js';

let kinds = [];

function input(param) {
  const name = `param-${param.name}`;
  const label = `${param.name}${param.unit ? ` (${param.unit.toLowerCase()})` : ''}`;
  const hint = `${param.default !== '' ? `default ${param.default}. ` : ''}${param.doc}`;
  if (param.file) {
    // The file's contents go in the field, as the CLI's flag of a file param sends them.
    return element('label', { title: hint }, `${label} `,
      element('input', { type: 'file', name, 'data-param': param.name }),
      element('small', { text: ` ${param.doc}` }));
  }
  if (param.type === 'boolean' && !param.repeated) {
    return element('label', { title: hint }, element('input', { type: 'checkbox', name, 'data-param': param.name }),
                   ` ${label}`);
  }
  // Text, not number inputs: a bad value goes to the gateway, whose message names the field.
  return element('label', { title: hint }, `${label} `,
    element('input', { type: 'text', name, 'data-param': param.name, placeholder: param.default,
                       value: param.default, size: '14' }),
    element('small', { text: ` ${param.doc}` }));
}

// A stored file chosen for a `*_blob_id` param (hidden on the CLI, which uploads a path): the
// blobs newest first, e.g. a floor plan's DXF for a scanplan job.
async function blobInput(param) {
  const { blobs } = await api('/api/blobs?page_size=1000');
  return element('label', { title: param.doc }, `${param.name} `,
    element('select', { name: `param-${param.name}`, 'data-param': param.name },
      element('option', { value: '', text: '(none)' }),
      ...blobs.reverse().map((blob) => element('option', {
        value: blob.id, text: `${blob.name} ${blob.id}${blob.job_id ? ` (job ${blob.job_id})` : ''}` }))),
    element('small', { text: ` ${param.doc}` }));
}

const isBlobParam = (p) => p.hidden && !p.repeated && p.name.endsWith('_blob_id');

let shownFor = 0;  // the latest showParams call: an earlier one still loading blobs yields
async function showParams() {
  const call = ++shownFor;
  const kind = kinds.find((k) => k.kind === document.getElementById('submit-kind').value);
  const params = (kind ? kind.params : []).filter((p) => p.name !== 'survey_id');
  const fields = await Promise.all(params.filter((p) => !p.hidden || isBlobParam(p))
      .map((p) => (isBlobParam(p) ? blobInput(p) : input(p))));
  if (call === shownFor) document.getElementById('params-fields').replaceChildren(...fields);
}

function base64(buffer) {
  let text = '';
  for (const byte of new Uint8Array(buffer)) text += String.fromCharCode(byte);
  return btoa(text);
}

async function valueOf(param, field) {
  if (param.file) {
    const [file] = field.files;
    if (!file) return '';
    // bytes fields are base64 in JSON.
    return param.type === 'bytes' ? base64(await file.arrayBuffer()) : file.text();
  }
  if (param.type === 'boolean' && !param.repeated) return field.checked;
  if (field.tagName === 'SELECT') return field.value;
  const text = field.value.trim();
  const one = (part) => {
    if (param.type !== 'number' && param.type !== 'integer') return part;
    return part !== '' && !Number.isNaN(Number(part)) ? Number(part) : part;
  };
  return param.repeated ? (text ? text.split(',').map((p) => one(p.trim())) : []) : one(text);
}

async function submit(event) {
  event.preventDefault();
  const error = document.getElementById('submit-error');
  error.textContent = '';
  for (const marked of document.querySelectorAll('#submit-form .invalid')) {
    marked.classList.remove('invalid');
  }
  const kind = kinds.find((k) => k.kind === document.getElementById('submit-kind').value);
  const params = {};
  for (const param of kind.params) {
    const field = document.querySelector(`#params-fields [data-param="${param.name}"]`);
    if (!field) continue;
    const value = await valueOf(param, field);
    if (value === '' || (Array.isArray(value) && value.length === 0)) continue;
    params[param.name] = value;
  }
  const survey = document.getElementById('submit-survey').value;
  if (survey && kind.params.some((p) => p.name === 'survey_id')) params.survey_id = survey;
  const depends = document.getElementById('submit-depends').value.split(',')
      .map((id) => id.trim()).filter(Boolean);
  try {
    await api('/api/jobs', {
      method: 'POST',
      json: { kind: kind.kind, params, survey_id: survey, depends_on: depends },
    });
  } catch (e) {
    error.textContent = e.message;
    const name = e.field.replace(/^params\./, '');
    const field = document.querySelector(`#params-fields [data-param="${name}"]`);
    if (field) field.classList.add('invalid');
  }
}

export async function paramsForm() {
  ({ kinds } = await api('/api/kinds'));
  const select = document.getElementById('submit-kind');
  select.replaceChildren(...kinds.filter((k) => k.kind !== 'checksum')
      .map((k) => element('option', { value: k.kind, text: `${k.kind}: ${k.summary}` })));
  select.addEventListener('change', () => showParams().catch(console.error));
  document.getElementById('submit-form').addEventListener('submit', submit);
  // Surveys ingested since the page loaded are offered once the form is opened.
  document.getElementById('submit-panel').addEventListener('toggle', () => {
    refreshSurveys().catch(console.error);
    showParams().catch(console.error);
  });
  await showParams();
}

// The surveys a job may be about, as they are now.
export async function refreshSurveys() {
  const { surveys } = await api('/api/surveys');
  const select = document.getElementById('submit-survey');
  const chosen = select.value;
  select.replaceChildren(element('option', { value: '', text: '(none)' }),
    ...surveys.map((s) => element('option', { value: s.id, text: `${s.id} ${s.name}` })));
  select.value = chosen;
}
