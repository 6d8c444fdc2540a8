// Runs before the app, as a classic script: unlike the app's module scripts and workers, a browser runs it from
// file:// too. Opened from a file, the app cannot start, so this says why and how to serve the folder instead.
(function () {
  if (location.protocol !== 'file:') return;
  var notice = document.getElementById('file-protocol');
  if (notice) notice.hidden = false;
})();
