// The dashboard in a real browser (headless Chromium driven by playwright-core): sign in, a
// wrong token and a viewer's limits, an upload cut in the middle that resumes, the one-step
// pipeline ingest -> ground -> floorplan with live progress, the height map zoomed from its
// tiles, the floor plan's layers switched, a deliverable downloaded and compared byte for byte
// with the store's copy (fetched over gRPC by the CLI). Screenshots of each page go to $OUT.
//
// Environment: SCANFORGE_BIN (the CLI), NODE_DEPS (the folder whose node_modules holds
// playwright-core), OUT (screenshots and the run's files), CHROMIUM (default /usr/bin/chromium).
import { execFileSync, spawn } from 'node:child_process';
import { createHash } from 'node:crypto';
import { existsSync, mkdirSync, readFileSync, rmSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join, resolve } from 'node:path';

const bin = process.env.SCANFORGE_BIN;
const out = process.env.OUT;
const chromiumPath = process.env.CHROMIUM || '/usr/bin/chromium';
const source = resolve(new URL('.', import.meta.url).pathname, '../..');
const require = createRequire(resolve(process.env.NODE_DEPS, 'package.json'));
const { chromium } = require('playwright-core');

let failures = 0;
function check(condition, what) {
  console.log(`${condition ? 'ok  ' : 'FAIL'} ${what}`);
  if (!condition) failures++;
}

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));
async function waitFor(what, predicate, seconds = 60) {
  for (let i = 0; i < seconds * 10; i++) {
    const value = await predicate();
    if (value) return value;
    await sleep(100);
  }
  throw new Error(`timed out waiting for ${what}`);
}

const sha256 = (bytes) => createHash('sha256').update(bytes).digest('hex');

rmSync(out, { recursive: true, force: true });
mkdirSync(out, { recursive: true });
const data = join(out, 'data');

// A small simulated hall: a few seconds of ingest, ground and floor plan on two cores.
execFileSync(bin, ['simulate', `--out=${join(out, 'sim')}`, '--hall=12x10', '--layout=empty',
                   '--ramp_rise=0', '--step_mrad=6', '--station_spacing=6', '--format=e57'],
             { stdio: 'ignore' });
const survey = join(out, 'sim', 'points.e57');

const server = spawn(bin, ['serve', `--data_dir=${data}`, '--listen=127.0.0.1:0',
                           '--http_listen=127.0.0.1:0', `--port_file=${join(out, 'port')}`,
                           `--http_port_file=${join(out, 'http_port')}`, '--workers=2'],
                     { stdio: ['ignore', 'ignore', 'pipe'] });
let serverLog = '';
server.stderr.on('data', (chunk) => { serverLog += chunk; });
let browser = null;

try {
  await waitFor('the server', () => existsSync(join(out, 'port')), 30);
  const grpcPort = readFileSync(join(out, 'port'), 'utf8').trim();
  const base = `http://127.0.0.1:${readFileSync(join(out, 'http_port'), 'utf8').trim()}`;
  const operator = readFileSync(join(data, 'operator.token'), 'utf8').trim();
  const viewer = readFileSync(join(data, 'tokens'), 'utf8').split('\n')
      .find((line) => line.startsWith('viewer ')).split(' ')[1];

  check((await fetch(`${base}/api/jobs`)).status === 401, 'the API without a token answers 401');

  browser = await chromium.launch({ executablePath: chromiumPath, headless: true,
                                    args: ['--no-sandbox'] });
  const context = await browser.newContext({ acceptDownloads: true, viewport: { width: 1280, height: 900 } });
  const page = await context.newPage();
  page.on('pageerror', (error) => { console.log(`page error: ${error.message}`); failures++; });
  const shot = (name) => page.screenshot({ path: join(out, `${name}.png`), fullPage: true });

  // A wrong token: the sign-in page again, with the reason.
  await page.goto(`${base}/?chunk_kib=256`);
  await page.fill('#signin-token', 'not-a-token');
  await page.click('#signin-form button');
  await page.waitForFunction(() => document.getElementById('signin-error').textContent !== '');
  check(await page.isVisible('#page-signin'), 'a wrong token gets the sign-in page');
  check(!(await page.isVisible('#nav')), 'a wrong token opens no page');
  await shot('signin');

  // A viewer sees the pages but may not submit.
  await page.fill('#signin-token', viewer);
  await page.click('#signin-form button');
  await page.waitForSelector('#nav', { state: 'visible' });
  check((await page.textContent('#whoami')).includes('viewer'), 'a viewer is signed in');
  check(!(await page.isVisible('#upload-form')), "the upload form is not a viewer's");
  check(await page.inputValue('#signin-token') === '', 'the token is not shown again');
  const viewerSubmit = await page.evaluate(async () =>
    (await fetch('/api/jobs', { method: 'POST', body: '{"kind": "ground"}' })).status);
  check(viewerSubmit === 403, `a viewer's session cannot submit (HTTP ${viewerSubmit})`);
  const viewerBearer = await fetch(`${base}/api/jobs`, {
    method: 'POST', headers: { Authorization: `Bearer ${viewer}` }, body: '{"kind": "ground"}' });
  check(viewerBearer.status === 403, `a viewer token cannot submit (HTTP ${viewerBearer.status})`);
  await page.click('#sign-out');
  await page.waitForSelector('#page-signin', { state: 'visible' });

  // The operator uploads with the connection cut once in the middle; the page resumes.
  await page.fill('#signin-token', operator);
  await page.click('#signin-form button');
  await page.waitForSelector('#upload-form', { state: 'visible' });
  let chunks = 0;
  let cut = false;
  await page.route('**/api/uploads/*?offset=*', async (route) => {
    if (route.request().method() === 'PUT' && ++chunks === 3 && !cut) {
      cut = true;
      return route.abort('connectionreset');
    }
    return route.continue();
  });
  // Files dropped on the zone are taken (a small one first, then the survey chosen instead).
  await page.evaluate(() => {
    const files = new DataTransfer();
    files.items.add(new File(['1 2 3\n'], 'dropped.xyz'));
    document.getElementById('drop-zone').dispatchEvent(
      new DragEvent('drop', { dataTransfer: files, bubbles: true, cancelable: true }));
  });
  check((await page.textContent('#upload-list')).includes('dropped.xyz'), 'a dropped file is listed');
  await page.setInputFiles('#upload-files', survey);
  await page.fill('#pipeline-heights', '0.1,2.5');
  // And a collision report of the CAD plugin example's vehicle along its path.
  await page.check('input[name=deliverable][value=collision]');
  await page.setInputFiles('#pipeline-vehicle', join(source, 'examples/cad_plugin/vehicle.json'));
  await page.setInputFiles('#pipeline-path', join(source, 'examples/cad_plugin/path.json'));
  await shot('surveys-upload');
  // Every progress bar value the jobs page shows, recorded as the page sets it.
  await page.evaluate(() => {
    window.progressSeen = {};
    new MutationObserver(() => {
      for (const row of document.querySelectorAll('#job-table tr[data-job]')) {
        const kind = row.dataset.kind;
        const value = row.querySelector('progress').value;
        (window.progressSeen[kind] ||= new Set()).add(`${row.dataset.state} ${value}`);
      }
    }).observe(document.querySelector('#job-table tbody'), { childList: true, subtree: true });
  });
  await page.click('#upload-start');
  await page.waitForFunction(() => location.hash.startsWith('#jobs/'), null, { timeout: 60000 });
  const note = await page.textContent('#upload-list');
  check(cut && note.includes('resumed'), `the cut upload resumed (${note.trim()})`);
  const { blobs } = await (await fetch(`${base}/api/blobs`, {
    headers: { Authorization: `Bearer ${operator}` } })).json();
  const stored = blobs.find((blob) => blob.name === 'points.e57');
  check(stored && stored.sha256_hex === sha256(readFileSync(survey)),
        'the stored survey has the file\'s SHA-256');

  // ingest -> ground -> floorplan, chained, watched live.
  const surveyId = decodeURIComponent(await page.evaluate(() => location.hash.split('/')[1]));
  await page.waitForSelector('#job-table tr[data-kind="floorplan"]');
  await waitFor('the pipeline', async () => page.evaluate(() =>
    ['ingest', 'ground', 'floorplan', 'collision', 'scanplan'].every((kind) =>
      document.querySelector(`#job-table tr[data-kind="${kind}"]`)?.dataset.state === 'SUCCEEDED')), 150);
  const seen = await page.evaluate(() => Object.fromEntries(
    Object.entries(window.progressSeen).map(([kind, values]) => [kind, [...values].sort()])));
  console.log(`progress values seen: ${JSON.stringify(seen)}`);
  // Each bar was drawn while its job ran and then full; a job that runs longer than a worker
  // heartbeat (a second) also shows the fractions in between.
  for (const kind of ['ingest', 'ground', 'floorplan']) {
    const values = seen[kind] || [];
    check(values.some((v) => v.startsWith('RUNNING ') && Number(v.split(' ')[1]) < 1) &&
          values.includes('SUCCEEDED 1'), `the ${kind} job's bar moved while it ran, to full`);
  }
  const chain = await page.evaluate(() => {
    const row = (kind) => document.querySelector(`#job-table tr[data-kind="${kind}"]`);
    return { ingest: row('ingest').dataset.job, ground: row('ground').dataset.job,
             groundDeps: row('ground').children[5].textContent,
             floorplanDeps: row('floorplan').children[5].textContent };
  });
  check(chain.groundDeps.includes(chain.ingest) && chain.floorplanDeps.includes(chain.ground),
        `the jobs are chained by depends_on (${JSON.stringify(chain)})`);
  await shot('jobs');

  // The submit form refuses a bad value, naming and marking the field.
  await page.click('#submit-panel summary');
  await page.selectOption('#submit-kind', 'floorplan');
  await page.waitForSelector('#params-fields [data-param="height_limits"]');
  await page.selectOption('#submit-survey', surveyId);
  await page.fill('#params-fields [data-param="threads"]', '1000');
  await page.click('#submit-form button[type=submit]');
  await page.waitForFunction(() => document.getElementById('submit-error').textContent !== '');
  check((await page.textContent('#submit-error')).includes('params.threads'),
        `a bad param is refused naming it (${await page.textContent('#submit-error')})`);
  check(await page.$eval('#params-fields [data-param="threads"]', (f) => f.classList.contains('invalid')),
        'the bad field is marked');
  await shot('submit-refused');

  // A scan plan on the floor plan's DXF, chosen among the stored files, from the same form.
  await page.selectOption('#submit-kind', 'scanplan');
  await page.waitForSelector('#params-fields [data-param="plan_blob_id"]');
  const dxf = await page.$eval('#params-fields [data-param="plan_blob_id"]', (select) =>
    [...select.options].find((o) => o.text.startsWith('floorplan.dxf')).value);
  await page.selectOption('#params-fields [data-param="plan_blob_id"]', dxf);
  await page.fill('#params-fields [data-param="layer"]', 'H2500');
  await page.fill('#params-fields [data-param="cell"]', '1');
  await page.click('#submit-form button[type=submit]');
  await waitFor('the scan plan', async () => page.evaluate(() =>
    document.querySelector('#job-table tr[data-kind="scanplan"]')?.dataset.state === 'SUCCEEDED'), 120);

  // The surveys list has it, with its scans and points.
  await page.goto(`${base}/#surveys`);
  await page.waitForSelector(`#survey-table tr[data-survey="${surveyId}"] img.thumbnail`);
  const points = await page.textContent(`#survey-table tr[data-survey="${surveyId}"] td.num:nth-of-type(5)`);
  check(Number(points.replace(/,/g, '')) > 0, `the survey is listed with its points (${points}) and a top view`);
  await shot('surveys');

  // The height map, from tiles only, zoomed in and out.
  const requests = [];
  page.on('request', (request) => requests.push(request.url()));
  await page.goto(`${base}/#results/${surveyId}`);
  await page.waitForSelector('#result-table tr[data-result="height_map.png"]');
  await page.click('#result-table tr[data-result="height_map.png"] button.view');
  await page.waitForFunction(() => document.getElementById('map-canvas').dataset.level !== undefined);
  const levelOf = () => page.evaluate(() => Number(document.getElementById('map-canvas').dataset.level));
  const scaleOf = () => page.evaluate(() => Number(document.getElementById('map-canvas').dataset.scale));
  const fitScale = await scaleOf();
  await page.click('#zoom-in');
  await page.click('#zoom-in');
  check(Math.abs(await scaleOf() - 4 * fitScale) < 1e-3, 'zooming in magnifies the map 4×');
  check(await levelOf() === 0, 'zoomed in, the map shows full-resolution tiles');
  await sleep(300);
  await shot('map-zoomed');
  for (let i = 0; i < 4; i++) await page.click('#zoom-out');
  await page.waitForFunction(() => Number(document.getElementById('map-canvas').dataset.level) > 0);
  await sleep(300);
  const tileLevels = new Set(requests.filter((url) => url.includes('/tiles/'))
      .map((url) => Number(url.split('/tiles/')[1].split('/')[0])));
  check(tileLevels.has(0) && [...tileLevels].some((level) => level > 0),
        `tiles of several levels were fetched (${[...tileLevels]})`);
  const heightMap = (await (await fetch(`${base}/api/surveys/${surveyId}/results`, {
    headers: { Authorization: `Bearer ${operator}` } })).json()).results
      .find((result) => result.name === 'height_map.png');
  check(!requests.some((url) => url.includes(`/api/blobs/${heightMap.blob_id}/content`)),
        'the map was never fetched whole');
  await shot('map');

  // The floor plan as SVG, its layers switched.
  await page.click('#result-table tr[data-result="floorplan.json"] button.view');
  await page.waitForSelector('#plan-svg g[data-layer]');
  const layers = await page.$$eval('#plan-layers input[data-layer]', (boxes) => boxes.map((b) => b.dataset.layer));
  check(layers.includes('H100') && layers.includes('H2500') && layers.includes('STRUCTURAL'),
        `the plan has its layers (${layers})`);
  const shown = (layer) => page.$eval(`#plan-svg g[data-layer="${layer}"]`, (g) => getComputedStyle(g).display !== 'none');
  await page.uncheck('#plan-layers input[data-layer="H2500"]');
  check(!(await shown('H2500')) && await shown('H100'), 'unticking H2500 hides that layer only');
  await shot('floorplan-without-H2500');
  await page.check('#plan-layers input[data-layer="H2500"]');
  check(await shown('H2500'), 'ticking H2500 shows it again');
  await shot('floorplan');

  // The planned stations and their walking route over the plan.
  await page.click('#result-table tr[data-result="stations.json"] button.view');
  await page.waitForSelector('#plan-svg g[data-layer="stations"]');
  const stationCount = await page.$$eval('#plan-svg circle.station', (dots) => dots.length);
  const routePoints = await page.$eval('#plan-svg g[data-layer="stations"] polyline.route',
                                       (line) => line.getAttribute('points').split(' ').length);
  check(stationCount > 0 && routePoints === stationCount,
        `the stations (${stationCount}) are drawn with their route`);
  await shot('stations');

  // The collision events over the plan, the list jumping to each.
  await page.click('#result-table tr[data-result="collisions.json"] button.view');
  await page.waitForSelector('#plan-events li button');
  const collisions = JSON.parse(await (await fetch(`${base}/api/blobs/${(await (await fetch(
    `${base}/api/surveys/${surveyId}/results`, { headers: { Authorization: `Bearer ${operator}` } }))
    .json()).results.find((r) => r.name === 'collisions.json').blob_id}/content`, {
    headers: { Authorization: `Bearer ${operator}` } })).text());
  const listed = await page.$$eval('#plan-events li', (items) => items.length);
  check(collisions.events.length > 0 && listed === collisions.events.length,
        `every collision event is listed (${listed} of ${collisions.events.length})`);
  const before = await page.getAttribute('#plan-svg', 'viewBox');
  await page.click('#plan-events li:nth-child(2) button');
  check(await page.$eval('#plan-svg circle[data-event="1"]', (c) => c.classList.contains('selected')) &&
        await page.getAttribute('#plan-svg', 'viewBox') !== before,
        'choosing an event marks it and moves the view to it');
  await shot('collisions');

  // A JSON report as tables.
  await page.click('#result-table tr[data-result="ground.json"] button.view');
  await page.waitForSelector('#table-view table');
  await shot('report');

  // A deliverable downloaded is the store's bytes.
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    page.click('#result-table tr[data-result="floorplan.dxf"] a.download'),
  ]);
  const downloaded = readFileSync(await download.path());
  const floorplanDxf = (await (await fetch(`${base}/api/surveys/${surveyId}/results`, {
    headers: { Authorization: `Bearer ${operator}` } })).json()).results
      .find((result) => result.name === 'floorplan.dxf');
  const storeCopy = join(out, 'store-floorplan.dxf');
  execFileSync(bin, ['fetch', `--gateway=127.0.0.1:${grpcPort}`, `--token=${operator}`,
                     `--blob=${floorplanDxf.blob_id}`, `--out=${storeCopy}`], { stdio: 'ignore' });
  check(downloaded.length > 0 && downloaded.equals(readFileSync(storeCopy)),
        `the downloaded floorplan.dxf (${downloaded.length} bytes) is the store's`);
} catch (error) {
  console.log(`FAIL ${error.stack}`);
  failures++;
} finally {
  if (browser) await browser.close();
  server.kill('SIGTERM');
  await new Promise((resolve) => server.on('exit', resolve));
  if (failures > 0) console.log(`--- server log ---\n${serverLog.slice(-4000)}`);
}
console.log(failures === 0 ? 'all checks passed' : `${failures} check(s) failed`);
process.exit(failures === 0 ? 0 : 1);
