/* pendpaper: a tap on a figure opens it full screen, zoomable (project issue 20, item 4).
 *
 * Every image of the book is a link to its full-resolution file (book/_ext/image_links.py); without
 * JavaScript the link opens the file.  With it, the file opens in an overlay on the page, at least
 * OPEN_ENLARGEMENT times as large as the figure in the page and centred on the point tapped (on a phone the
 * whole screen is little wider than the text column, so the view fitted to the screen would hardly enlarge
 * it): pinch (two fingers) or the mouse wheel zooms about the fingers or the pointer, one finger or the
 * mouse drags the zoomed image, a double tap shows the whole figure or zooms back in, and a tap, the close
 * button or Escape closes it.
 * Registered in _config.yml (html_js_files); styles in book/_static/zoom.css.  No library, no network.
 */
(function () {
  "use strict";
  var MAX_SCALE = 8;
  var OPEN_ENLARGEMENT = 2;   // the view opens at least this many times the figure's width in the page

  function open(link, img, tapX, tapY) {
    var overlay = document.createElement("div");
    overlay.className = "pp-zoom";
    overlay.setAttribute("role", "dialog");
    overlay.setAttribute("aria-modal", "true");
    overlay.setAttribute("aria-label", "Figure, zoomable: " + (img.alt || ""));
    var big = document.createElement("img");
    big.src = link.href;
    big.alt = img.alt || "";
    big.draggable = false;
    var close = document.createElement("button");
    close.type = "button";
    close.className = "pp-zoom-close";
    close.setAttribute("aria-label", "Close the zoomed figure");
    close.textContent = "\u00d7";
    var hint = document.createElement("p");
    hint.className = "pp-zoom-hint";
    hint.textContent = "Pinch or scroll to zoom, drag to move, double-tap for the whole figure; tap or Esc to close.";
    overlay.append(big, close, hint);
    document.body.appendChild(overlay);
    document.documentElement.classList.add("pp-zoom-open");

    var scale = 1, x = 0, y = 0;            // the image's transform: translate(x, y) scale(scale)
    var pointers = new Map();              // pointerId -> {x, y}
    var start = null;                      // the gesture's start: pointers, transform, time, moved
    var lastTap = 0;

    function apply() {
      big.style.transform = "translate(" + x + "px, " + y + "px) scale(" + scale + ")";
    }
    function zoomAt(cx, cy, factor) {      // zoom by factor about the screen point (cx, cy)
      var next = Math.min(MAX_SCALE, Math.max(1, scale * factor));
      var r = big.getBoundingClientRect();
      var ox = r.left + r.width / 2, oy = r.top + r.height / 2;   // the image's centre now
      var k = next / scale;
      x += (cx - ox) * (1 - k);
      y += (cy - oy) * (1 - k);
      scale = next;
      if (scale === 1) { x = 0; y = 0; }
      apply();
    }
    function shut() {
      document.removeEventListener("keydown", onKey, true);
      overlay.remove();
      document.documentElement.classList.remove("pp-zoom-open");
      link.focus();
    }
    function onKey(event) {
      if (event.key === "Escape") { event.preventDefault(); shut(); }
    }
    function spread() {
      var p = Array.from(pointers.values());
      return p.length < 2 ? 0 : Math.hypot(p[0].x - p[1].x, p[0].y - p[1].y);
    }
    function centre() {
      var p = Array.from(pointers.values()), n = p.length;
      return {x: p.reduce(function (s, q) { return s + q.x; }, 0) / n,
              y: p.reduce(function (s, q) { return s + q.y; }, 0) / n};
    }

    var inPage = img.getBoundingClientRect().width;
    function enlarge() {                   // open OPEN_ENLARGEMENT times the figure in the page, about the tap
      var fitted = big.getBoundingClientRect().width;   // scale 1: the whole figure on the screen
      if (fitted > 0 && inPage > 0) zoomAt(tapX, tapY, OPEN_ENLARGEMENT * inPage / fitted);
    }
    if (big.complete && big.naturalWidth) enlarge(); else big.addEventListener("load", enlarge, {once: true});

    overlay.addEventListener("wheel", function (event) {
      event.preventDefault();
      zoomAt(event.clientX, event.clientY, Math.exp(-event.deltaY / 300));
    }, {passive: false});
    overlay.addEventListener("pointerdown", function (event) {
      if (event.target === close) return;
      overlay.setPointerCapture(event.pointerId);
      pointers.set(event.pointerId, {x: event.clientX, y: event.clientY});
      var c = centre();
      start = {spread: spread(), cx: c.x, cy: c.y, x: x, y: y, scale: scale, time: Date.now(),
               moved: start ? true : false, many: pointers.size > 1 || (start && start.many)};
    });
    overlay.addEventListener("pointermove", function (event) {
      if (!pointers.has(event.pointerId) || !start) return;
      pointers.set(event.pointerId, {x: event.clientX, y: event.clientY});
      var c = centre();
      if (Math.hypot(c.x - start.cx, c.y - start.cy) > 8) start.moved = true;
      if (pointers.size >= 2 && start.spread > 0) {
        var wanted = start.scale * spread() / start.spread;
        zoomAt(c.x, c.y, wanted / scale);
        start.moved = true;
      } else if (scale > 1) {
        x = start.x + c.x - start.cx;
        y = start.y + c.y - start.cy;
        apply();
      }
    });
    function release(event) {
      if (!pointers.has(event.pointerId)) return;
      pointers.delete(event.pointerId);
      if (pointers.size > 0) {             // a finger of a pinch lifted: carry on with the other
        var c = centre();
        start = {spread: 0, cx: c.x, cy: c.y, x: x, y: y, scale: scale, time: start.time, moved: true, many: true};
        return;
      }
      var tap = start && !start.moved && !start.many && Date.now() - start.time < 500;
      start = null;
      if (!tap || event.type === "pointercancel") return;
      var now = Date.now();
      if (now - lastTap < 350) {           // a double tap: zoom in, or back out
        lastTap = 0;
        clearTimeout(overlay.pendingClose);
        zoomAt(event.clientX, event.clientY, scale > 1 ? 1 / scale : OPEN_ENLARGEMENT * inPage /
               big.getBoundingClientRect().width);
        return;
      }
      lastTap = now;
      overlay.pendingClose = setTimeout(shut, 360);   // a single tap closes, unless a second one follows
    }
    overlay.addEventListener("pointerup", release);
    overlay.addEventListener("pointercancel", release);
    close.addEventListener("click", function (event) { event.stopPropagation(); shut(); });
    document.addEventListener("keydown", onKey, true);
    close.focus();
  }

  document.addEventListener("click", function (event) {
    if (event.defaultPrevented || event.button !== 0 || event.ctrlKey || event.metaKey || event.shiftKey) return;
    var link = event.target.closest && event.target.closest("a.image-reference");
    var img = link && link.querySelector("img");
    if (!img) return;
    event.preventDefault();
    open(link, img, event.clientX, event.clientY);
  });
})();
