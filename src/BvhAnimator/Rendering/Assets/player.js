(function () {
  'use strict';
  var meta = JSON.parse(document.getElementById('bvh-meta').textContent);
  var n = meta.nodeCount, frames = meta.frameCount;
  var ft = meta.frameTime > 0 ? meta.frameTime : 1 / 30;
  var names = meta.names, parents = meta.parents, isEnd = meta.isEndSite;
  var bmin = meta.bounds.min, bmax = meta.bounds.max;
  var W = meta.view.width, H = meta.view.height;
  var center = meta.view.center, scale = meta.view.scale;
  var yaw0 = meta.view.yaw, pitch0 = meta.view.pitch;

  function decode(text) {
    text = text.trim();
    var bytes;
    if (typeof Uint8Array.fromBase64 === 'function') {
      try { bytes = Uint8Array.fromBase64(text); } catch (e) { bytes = null; }
    }
    if (!bytes) {
      var s = atob(text), len = s.length;
      bytes = new Uint8Array(len);
      for (var i = 0; i < len; i++) { bytes[i] = s.charCodeAt(i); }
    }
    var count = n * 3 * frames;
    if (bytes.length < count * 2) { throw new Error('bvh-data holds ' + bytes.length + ' bytes; ' + count * 2 + ' are needed'); }
    var little = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1;
    if (little && bytes.byteOffset % 2 === 0) { return new Int16Array(bytes.buffer, bytes.byteOffset, count); }
    var out = new Int16Array(count), dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    for (var k = 0; k < count; k++) { out[k] = dv.getInt16(k * 2, true); }
    return out;
  }
  var dataElement = document.getElementById('bvh-data');
  var q = decode(dataElement.textContent);
  // The text is no longer needed: drop it, which also keeps DOM dumps small.
  dataElement.textContent = '';
  var step = [(bmax[0] - bmin[0]) / 65535, (bmax[1] - bmin[1]) / 65535, (bmax[2] - bmin[2]) / 65535];

  var canvas = document.getElementById('view'), ctx = canvas.getContext('2d');
  var tip = document.getElementById('tip'), playButton = document.getElementById('play');
  var slider = document.getElementById('slider'), speedSelect = document.getElementById('speed');
  var readout = document.getElementById('readout');

  // The page fits the window: the canvas shrinks (keeping its shape, never past its own size) so that the controls
  // below it stay in view; the drawing keeps its resolution and only its display size changes.
  var bar = document.getElementById('bar');
  function fit() {
    var room = window.innerHeight - bar.offsetHeight;
    var across = document.documentElement.clientWidth || window.innerWidth || W;
    var width = Math.min(W, across, room > 0 ? room * W / H : W);
    width = Math.max(Math.floor(width), Math.min(W, 120));
    canvas.style.width = width + 'px';
    canvas.style.height = Math.round(width * H / W) + 'px';
  }
  window.addEventListener('resize', fit);
  if (typeof ResizeObserver === 'function') { new ResizeObserver(fit).observe(bar); } // the controls wrap as the readout fills
  slider.max = String(Math.max(0, frames - 1));

  // The camera: SkeletonView's orientation RotateY(yaw) * RotateX(-pitch), entry by entry.
  function sinCosDeg(d) {
    var r = Math.abs(d) <= 180 ? d : d - 360 * Math.round(d / 360);
    if (r === Math.floor(r)) {
      if (r === 0) { return [0, 1]; }
      if (r === 90) { return [1, 0]; }
      if (r === -90) { return [-1, 0]; }
      if (r === 180 || r === -180) { return [0, -1]; }
    }
    var a = r * (Math.PI / 180);
    return [Math.sin(a), Math.cos(a)];
  }
  var yaw = yaw0, pitch = pitch0, right, up, fwd;
  function setCamera(y, p) {
    yaw = y;
    pitch = Math.max(-90, Math.min(90, p));
    var a = sinCosDeg(yaw), b = sinCosDeg(-pitch);
    var s1 = a[0], c1 = a[1], s2 = b[0], c2 = b[1];
    right = [c1, 0, -s1];
    up = [s1 * s2, c2, c1 * s2];
    fwd = [-(s1 * c2), s2, -(c1 * c2)];
  }
  setCamera(yaw0, pitch0);

  var frame = 0, world = new Float64Array(n * 3), worldFrame = -1;
  var sx = new Float64Array(n), sy = new Float64Array(n), depth = new Float64Array(n);
  function loadFrame(f) {
    if (worldFrame === f) { return; }
    var base = f * n * 3;
    for (var i = 0; i < n; i++) {
      for (var k = 0; k < 3; k++) {
        world[i * 3 + k] = bmin[k] + (q[base + i * 3 + k] + 32768) * step[k];
      }
    }
    worldFrame = f;
  }
  function projectPoint(x, y, z) {
    var dx = x - center[0], dy = y - center[1], dz = z - center[2];
    return [W / 2 + (dx * right[0] + dy * right[1] + dz * right[2]) * scale,
            H / 2 - (dx * up[0] + dy * up[1] + dz * up[2]) * scale];
  }
  function projectAll() {
    for (var i = 0; i < n; i++) {
      var x = world[i * 3], y = world[i * 3 + 1], z = world[i * 3 + 2];
      var p = projectPoint(x, y, z);
      sx[i] = p[0]; sy[i] = p[1];
      depth[i] = x * fwd[0] + y * fwd[1] + z * fwd[2];
    }
  }

  // Left and right limbs get their own hues; depth sets the lightness (near is darker).
  function side(name) {
    if (/left/i.test(name) || /^[lL][A-Z_]/.test(name) || /[._][lL]$/.test(name)) { return 1; }
    if (/right/i.test(name) || /^[rR][A-Z_]/.test(name) || /[._][rR]$/.test(name)) { return 2; }
    return 0;
  }
  var sides = names.map(side), hues = [222, 212, 4], sats = [14, 62, 62];
  function color(i, t) {
    var s = sides[i];
    return 'hsl(' + hues[s] + ',' + sats[s] + '%,' + (28 + 32 * t).toFixed(1) + '%)';
  }

  var lineWidth = Math.max(2, Math.round(Math.min(W, H) / 130));
  var head = meta.head, headChild = -1;
  for (var c = 0; c < n; c++) { if (parents[c] === head && head >= 0) { headChild = c; break; } }

  function niceStep(x) {
    var e = Math.pow(10, Math.floor(Math.log(x) / Math.LN10)), m = x / e;
    return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * e;
  }
  function drawGrid() {
    var xr = bmax[0] - bmin[0], yr = bmax[1] - bmin[1], zr = bmax[2] - bmin[2];
    var extent = Math.max(xr, zr, yr * 0.5);
    if (!(extent > 0)) { return; }
    var pad = extent * 0.25, g = niceStep(extent / 8), y0 = bmin[1];
    var x0 = Math.floor((bmin[0] - pad) / g) * g, x1 = Math.ceil((bmax[0] + pad) / g) * g;
    var z0 = Math.floor((bmin[2] - pad) / g) * g, z1 = Math.ceil((bmax[2] + pad) / g) * g;
    if ((x1 - x0) / g > 400 || (z1 - z0) / g > 400) { return; }
    ctx.save();
    ctx.lineWidth = 1;
    ctx.strokeStyle = '#e4e6ea';
    ctx.beginPath();
    for (var x = x0; x <= x1 + g * 1e-6; x += g) {
      var a = projectPoint(x, y0, z0), b = projectPoint(x, y0, z1);
      ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]);
    }
    for (var z = z0; z <= z1 + g * 1e-6; z += g) {
      var d = projectPoint(x0, y0, z), e = projectPoint(x1, y0, z);
      ctx.moveTo(d[0], d[1]); ctx.lineTo(e[0], e[1]);
    }
    ctx.stroke();
    ctx.restore();
  }

  function render() {
    ctx.setTransform(canvas.width / W, 0, 0, canvas.height / H, 0, 0);
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, W, H);
    drawGrid();
    if (frames > 0 && n > 0) {
      loadFrame(frame);
      projectAll();
      var dmin = Infinity, dmax = -Infinity, i;
      for (i = 0; i < n; i++) { dmin = Math.min(dmin, depth[i]); dmax = Math.max(dmax, depth[i]); }
      var span = dmax - dmin > 1e-12 ? dmax - dmin : 1;
      // Bones (kind 0), joint dots (1) and the head (2), drawn from far to near.
      var items = [];
      for (i = 0; i < n; i++) {
        if (parents[i] >= 0) { items.push([(depth[i] + depth[parents[i]]) / 2, 0, i]); }
        if (!isEnd[i] && i !== head) { items.push([depth[i] - span * 1e-6, 1, i]); }
      }
      var hx = 0, hy = 0, hr = 0;
      if (head >= 0) {
        var h3 = head * 3, wx = world[h3], wy = world[h3 + 1], wz = world[h3 + 2], len;
        if (headChild >= 0) {
          var c3 = headChild * 3, cx = world[c3], cy = world[c3 + 1], cz = world[c3 + 2];
          len = Math.hypot(cx - wx, cy - wy, cz - wz) * 0.55;
          wx = (wx + cx) / 2; wy = (wy + cy) / 2; wz = (wz + cz) / 2;
        } else if (parents[head] >= 0) {
          var p3 = parents[head] * 3;
          len = Math.hypot(world[p3] - wx, world[p3 + 1] - wy, world[p3 + 2] - wz) * 0.4;
        } else {
          len = 0;
        }
        var hp = projectPoint(wx, wy, wz);
        hx = hp[0]; hy = hp[1];
        hr = Math.max(lineWidth * 1.6, Math.min(len * scale, Math.min(W, H) / 6));
        items.push([wx * fwd[0] + wy * fwd[1] + wz * fwd[2], 2, head]);
      }
      items.sort(function (a, b) { return b[0] - a[0] || a[1] - b[1] || a[2] - b[2]; });
      ctx.lineCap = 'round';
      ctx.lineJoin = 'round';
      for (var k = 0; k < items.length; k++) {
        var it = items[k], j = it[2], t = Math.max(0, Math.min(1, (it[0] - dmin) / span));
        if (it[1] === 0) {
          ctx.strokeStyle = color(j, t);
          ctx.lineWidth = lineWidth;
          ctx.beginPath();
          ctx.moveTo(sx[parents[j]], sy[parents[j]]);
          ctx.lineTo(sx[j], sy[j]);
          ctx.stroke();
        } else if (it[1] === 1) {
          ctx.fillStyle = color(j, Math.max(0, t - 0.15));
          ctx.beginPath();
          ctx.arc(sx[j], sy[j], lineWidth * 0.85, 0, Math.PI * 2);
          ctx.fill();
        } else {
          ctx.fillStyle = color(j, Math.min(1, t + 0.35));
          ctx.strokeStyle = color(j, t);
          ctx.lineWidth = Math.max(1.5, lineWidth * 0.5);
          ctx.beginPath();
          ctx.arc(hx, hy, hr, 0, Math.PI * 2);
          ctx.fill();
          ctx.stroke();
        }
      }
    }
    if (String(slider.value) !== String(frame)) { slider.value = String(frame); }
    readout.textContent = 'Frame ' + frame + ' / ' + Math.max(0, frames - 1) + ' \u00b7 ' +
      (frame * ft).toFixed(2) + ' s / ' + (frames * ft).toFixed(2) + ' s';
    document.body.dataset.frame = String(frame);
    if (document.body.dataset.ready !== '1') { document.body.dataset.ready = '1'; }
  }

  // Playback: requestAnimationFrame, or 16 ms timers when the page is hidden or frames do not come.
  var playing = false, speed = 1, playTime = 0, lastNow = null, tickToken = 0, rafWorks = true;
  function requestTick() {
    var token = ++tickToken;
    function run() {
      if (token !== tickToken) { return; }
      tickToken++;
      tick();
    }
    if (rafWorks && document.visibilityState !== 'hidden' && typeof requestAnimationFrame === 'function') {
      requestAnimationFrame(function () { rafWorks = true; run(); });
      setTimeout(function () { if (token === tickToken) { rafWorks = false; run(); } }, 100);
    } else {
      setTimeout(run, 16);
    }
  }
  function tick() {
    if (!playing) { return; }
    var now = performance.now();
    if (lastNow !== null) { playTime += Math.min(Math.max(0, now - lastNow), 1000) / 1000 * speed; }
    lastNow = now;
    var total = frames * ft;
    if (playTime >= total) { playTime %= total; }
    var f = Math.min(frames - 1, Math.max(0, Math.floor(playTime / ft + 1e-9)));
    if (f !== frame) { frame = f; render(); }
    requestTick();
  }
  function play() {
    if (frames < 2) { pause(); return; }
    if (!playing) { playing = true; lastNow = null; playTime = frame * ft; requestTick(); }
    playButton.textContent = 'Pause';
  }
  function pause() {
    playing = false;
    tickToken++;
    playButton.textContent = 'Play';
  }
  function setFrame(f) {
    f = Math.floor(Number(f));
    if (!isFinite(f)) { f = 0; }
    frame = Math.max(0, Math.min(Math.max(0, frames - 1), f));
    playTime = frame * ft;
    lastNow = null;
    render();
  }
  document.addEventListener('visibilitychange', function () {
    rafWorks = true;
    if (playing) { lastNow = null; requestTick(); }
  });

  playButton.addEventListener('click', function () { if (playing) { pause(); } else { play(); } });
  slider.addEventListener('input', function () { setFrame(slider.value); });
  speedSelect.addEventListener('change', function () {
    var s = Number(speedSelect.value);
    speed = s > 0 ? s : 1;
    playTime = frame * ft;
  });
  document.addEventListener('keydown', function (e) {
    var t = e.target;
    if (t && (t.tagName === 'INPUT' || t.tagName === 'SELECT' || t.tagName === 'BUTTON')) { return; }
    if (e.key === ' ') { if (playing) { pause(); } else { play(); } e.preventDefault(); }
    else if (e.key === 'ArrowRight') { pause(); setFrame(frame + 1); e.preventDefault(); }
    else if (e.key === 'ArrowLeft') { pause(); setFrame(frame - 1); e.preventDefault(); }
  });

  // Orbit by dragging, reset by double-clicking, joint names on hover.
  var drag = null;
  function canvasPoint(e) {
    var r = canvas.getBoundingClientRect();
    return [(e.clientX - r.left) * W / (r.width || W), (e.clientY - r.top) * H / (r.height || H), r];
  }
  canvas.addEventListener('pointerdown', function (e) {
    if (e.button !== 0) { return; }
    drag = { x: e.clientX, y: e.clientY, yaw: yaw, pitch: pitch };
    canvas.classList.add('dragging');
    tip.style.display = 'none';
    if (canvas.setPointerCapture) { try { canvas.setPointerCapture(e.pointerId); } catch (err) { } }
  });
  function endDrag() { drag = null; canvas.classList.remove('dragging'); }
  canvas.addEventListener('pointerup', endDrag);
  canvas.addEventListener('pointercancel', endDrag);
  canvas.addEventListener('pointermove', function (e) {
    if (drag) {
      var p = Math.max(-89, Math.min(89, drag.pitch + (e.clientY - drag.y) * 0.5));
      setCamera(drag.yaw - (e.clientX - drag.x) * 0.5, p);
      render();
      return;
    }
    var pt = canvasPoint(e), best = -1, bestD = 100;
    for (var i = 0; i < n && frames > 0; i++) {
      var dx = sx[i] - pt[0], dy = sy[i] - pt[1], d = dx * dx + dy * dy;
      if (d <= bestD) { bestD = d; best = i; }
    }
    if (best < 0) { tip.style.display = 'none'; return; }
    var k = pt[2].width / W || 1;
    tip.textContent = names[best];
    tip.style.left = (sx[best] * k + 12) + 'px';
    tip.style.top = (sy[best] * (pt[2].height / H || 1) - 28) + 'px';
    tip.style.display = 'block';
  });
  canvas.addEventListener('pointerleave', function () { tip.style.display = 'none'; });
  canvas.addEventListener('dblclick', function () { setCamera(yaw0, pitch0); render(); });

  // #frame=N starts paused at N; #play plays (the default without #frame).
  function applyHash() {
    var h = location.hash || '';
    var m = /(?:^#|[&;,])frame=(-?\d+)/.exec(h);
    var autoplay = /(?:^#|[&;,])play(?:$|[&;,=])/.test(h);
    if (m) {
      pause();
      setFrame(parseInt(m[1], 10));
      if (autoplay) { play(); }
    } else {
      pause();
      setFrame(0);
      play();
    }
  }
  window.addEventListener('hashchange', applyHash);

  window.bvhViewer = {
    get frame() { return frame; },
    set frame(f) { setFrame(f); },
    get playing() { return playing; },
    get yaw() { return yaw; },
    get pitch() { return pitch; },
    nodeCount: n,
    frameCount: frames,
    frameTime: ft,
    names: names.slice(),
    project: function (i) {
      if (!(i >= 0 && i < n) || frames === 0) { return [NaN, NaN]; }
      loadFrame(frame);
      var p = projectPoint(world[i * 3], world[i * 3 + 1], world[i * 3 + 2]);
      return canvas.width === W && canvas.height === H ? p : [p[0] * canvas.width / W, p[1] * canvas.height / H];
    },
    setFrame: function (f) { pause(); setFrame(f); },
    setView: function (y, p) { setCamera(Number(y), Number(p)); render(); },
    resetView: function () { setCamera(yaw0, pitch0); render(); },
    play: play,
    pause: pause
  };

  applyHash();
  fit();
})();
