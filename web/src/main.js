// Entry point of the page: starts the app, fills the log list and, with ?replay=PATH in the
// URL, opens that log at once.
import { App } from './app.js';
import { installFormationLink } from './formation/link.js';
import { mountLive } from './live_ui.js';

const app = new App({
  document,
  window,
  fetch: (url) => fetch(url),
  now: () => performance.now(),
  raf: (fn) => requestAnimationFrame(fn),
});
window.gliders = app; // for the browser test and for poking around in the console
app.bootMs = performance.now(); // navigation start → modules loaded and the app built
app.start();
window.formationLink = installFormationLink(app, document, window); // "open formation at this ball position"

const wanted = new URLSearchParams(location.search).get('replay');
// Both requests at once: the replay does not wait for the list.
if (wanted) app.load(wanted);
app.loadList();

// Live mode (live_ui.js): the connect box, ?live=HOST:PORT (or ?live= for gliders view --live).
window.glidersLive = mountLive(app, {
  WebSocket: window.WebSocket, EventSource: window.EventSource, fetch: (url, init) => fetch(url, init),
  setTimeout: (fn, ms) => setTimeout(fn, ms), clearTimeout: (id) => clearTimeout(id), location,
  wallNow: () => performance.timeOrigin + performance.now(),
});
