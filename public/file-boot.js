// Opened from disk (file://): Chromium refuses module scripts there, so load the classic build of
// the deck (dist/file/, built by scripts/file-build.mjs) unless the module build has already
// started (module scripts run before DOMContentLoaded). Over http(s) this does nothing.
(function () {
  if (location.protocol !== 'file:') return;
  var base = document.currentScript ? document.currentScript.src.replace(/[^/]*$/, '') : './';
  function help() {
    var p = document.createElement('p');
    p.className = 'file-help';
    p.setAttribute('role', 'alert');
    p.textContent =
      'This browser will not run the deck from a file: in the deck\'s folder run "python3 -m http.server 8000" and open http://localhost:8000 instead.';
    document.body.prepend(p);
  }
  function load() {
    if (window.__keyframingStarted) return;
    var css = document.createElement('link');
    css.rel = 'stylesheet';
    css.href = base + 'file/deck.css';
    document.head.appendChild(css);
    var js = document.createElement('script');
    js.src = base + 'file/deck.js';
    js.onerror = help;
    js.onload = function () {
      if (!window.__keyframingStarted) help();
    };
    document.head.appendChild(js);
  }
  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', load);
  else load();
})();
