// The dashboard's pages, one shown at a time by the address's #fragment: #surveys, #jobs,
// #results/SURVEY. Without a session every page is the sign-in page.
import { currentSession, signIn, signOut, whenSignedOut } from './api.js';
import { showSurveys } from './surveys.js';
import { showJobs, startJobs, stopJobs } from './jobs.js';
import { showResults } from './results.js';

let session = null;

function showPage(name) {
  for (const page of document.querySelectorAll('.page')) page.hidden = page.id !== `page-${name}`;
}

function showSignIn(message = '') {
  session = null;
  stopJobs();
  document.body.classList.remove('role-operator', 'role-viewer');
  document.getElementById('nav').hidden = true;
  document.getElementById('signin-error').textContent = message;
  showPage('signin');
}

async function route() {
  if (!session) return showSignIn();
  const [name, ...rest] = (location.hash.slice(1) || 'surveys').split('/');
  const argument = rest.join('/');
  if (name === 'jobs') {
    showPage('jobs');
    await showJobs(session, argument);
  } else if (name === 'results' && argument) {
    showPage('results');
    await showResults(decodeURIComponent(argument));
  } else {
    showPage('surveys');
    await showSurveys(session);
  }
}

function signedIn(newSession) {
  session = newSession;
  document.body.classList.add(`role-${session.role}`);
  document.getElementById('nav').hidden = false;
  document.getElementById('whoami').textContent = `signed in as ${session.role}`;
  // Job events are followed from sign-in on, so the jobs page misses no change made meanwhile.
  startJobs();
  return route();
}

document.getElementById('signin-form').addEventListener('submit', async (event) => {
  event.preventDefault();
  const input = document.getElementById('signin-token');
  try {
    const newSession = await signIn(input.value);
    input.value = '';  // never shown again
    await signedIn(newSession);
  } catch (error) {
    input.value = '';
    showSignIn(error.status === 401 ? 'That token is not accepted here.' : error.message);
  }
});

document.getElementById('sign-out').addEventListener('click', async () => {
  await signOut().catch(() => {});
  showSignIn();
});

whenSignedOut(() => showSignIn('The session ended; sign in again.'));
window.addEventListener('hashchange', () => route().catch(console.error));

currentSession().then(signedIn, () => showSignIn());
