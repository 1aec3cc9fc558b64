// A JSON report (ground.json, floorplan.json's report, ingest.json, ...) as tables a person
// reads: the top level's plain values as one table, each list of objects as its own table with
// a column per key (flatness per lane, regions, per-phase times).
import { element } from './api.js';

const plain = (value) => value === null || typeof value !== 'object';

function cell(value) {
  if (plain(value)) return typeof value === 'number' ? value.toLocaleString('en') : String(value);
  return JSON.stringify(value);
}

function objectTable(rows) {
  const keys = [...new Set(rows.flatMap((row) => Object.keys(row)))];
  return element('table', {},
    element('thead', {}, element('tr', {}, ...keys.map((key) => element('th', { text: key })))),
    element('tbody', {}, ...rows.map((row) =>
      element('tr', {}, ...keys.map((key) => element('td', { text: cell(row[key]) }))))));
}

export function reportTables(report, title = '') {
  const parts = [];
  const values = Object.entries(report).filter(([, value]) => plain(value) ||
      (Array.isArray(value) && value.every(plain)));
  if (values.length) {
    parts.push(element('table', {}, element('tbody', {}, ...values.map(([key, value]) =>
      element('tr', {}, element('th', { text: key }), element('td', { text: cell(value) }))))));
  }
  for (const [key, value] of Object.entries(report)) {
    const name = title ? `${title}.${key}` : key;
    if (Array.isArray(value) && value.length && value.every((v) => !plain(v) && !Array.isArray(v))) {
      parts.push(element('h4', { text: name }), objectTable(value));
    } else if (!plain(value) && !Array.isArray(value)) {
      parts.push(element('h4', { text: name }), ...reportTables(value, name));
    }
  }
  return parts;
}
