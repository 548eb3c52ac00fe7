#include "report/page_assets.hpp"

namespace biped9::report {

const char* const kPageCss = R"css(
:root { --ink: #1f2328; --muted: #5d646d; --line: #d8dde3; --bg: #f6f7f9; --card: #fff;
  --pass: #1a7f37; --pass-bg: #dafbe1; --fail: #c62828; --fail-bg: #ffe4e4; --na: #6e7781;
  --accent: #2f6db5; }
* { box-sizing: border-box; }
body { margin: 0; font: 15px/1.5 system-ui, -apple-system, "Segoe UI", "DejaVu Sans", sans-serif;
  color: var(--ink); background: var(--bg); }
main, header .inner, footer { max-width: 1240px; margin: 0 auto; padding: 0 24px; }
header { color: #fff; padding: 22px 0 18px; }
header.pass { background: linear-gradient(90deg, #1a7f37, #2c974b); }
header.fail { background: linear-gradient(90deg, #b42318, #d13a2f); }
header h1 { margin: 0; font-size: 26px; font-weight: 650; }
header .verdict { font-size: 20px; margin: 6px 0 2px; font-weight: 600; }
header p.meta { margin: 0; color: #fff; opacity: .92; font-size: 14px; }
header code { background: rgba(255,255,255,.18); padding: 1px 5px; border-radius: 4px; }
section { background: var(--card); border: 1px solid var(--line); border-radius: 10px;
  padding: 18px 22px; margin: 20px 0; }
section.failures { border-color: #f1aeb5; background: #fff8f8; }
h2 { margin: 0 0 12px; font-size: 21px; display: flex; align-items: center; gap: 10px; }
h3 { margin: 22px 0 10px; font-size: 16px; color: #333; border-bottom: 1px solid var(--line);
  padding-bottom: 4px; }
a { color: var(--accent); }
p.meta { color: var(--muted); margin: 0 0 12px; }
table { border-collapse: collapse; width: 100%; font-size: 14px; }
th, td { text-align: left; padding: 5px 9px; border-bottom: 1px solid #eceff2; vertical-align: top; }
th { background: #f3f5f7; font-weight: 600; color: #333; }
td.num { font-variant-numeric: tabular-nums; white-space: nowrap; text-align: right; }
td.where { color: var(--muted); font-size: 13px; }
tr.fail td { background: var(--fail-bg); }
.badge { display: inline-block; min-width: 44px; text-align: center; border-radius: 999px;
  padding: 1px 9px; font-size: 12px; font-weight: 700; text-transform: uppercase; }
.badge.pass { background: var(--pass-bg); color: var(--pass); }
.badge.fail { background: var(--fail); color: #fff; }
.badge.na { background: #eaeef2; color: var(--na); }
nav.toc { display: flex; flex-wrap: wrap; gap: 8px; margin-top: 12px; }
nav.toc a { text-decoration: none; border: 1px solid var(--line); border-radius: 8px;
  padding: 4px 10px; color: var(--ink); background: #fafbfc; }
.grid2 { display: grid; grid-template-columns: repeat(auto-fit, minmax(340px, 1fr)); gap: 14px; }
dl.params { display: grid; grid-template-columns: max-content 1fr; gap: 2px 14px; margin: 0; }
dl.params dt { color: var(--muted); }
dl.params dd { margin: 0; }
.figures { display: grid; grid-template-columns: repeat(auto-fill, minmax(520px, 1fr)); gap: 14px; }
figure { margin: 0; border: 1px solid #eceff2; border-radius: 8px; padding: 6px; background: #fff; }
figure img { width: 100%; height: auto; display: block; }
figcaption { font-size: 13px; color: var(--muted); padding: 4px 2px 0; }
pre.log { background: #f6f8fa; border: 1px solid #eceff2; border-radius: 6px; padding: 10px;
  font-size: 12.5px; overflow-x: auto; max-height: 320px; }
.failure-note { background: var(--fail-bg); border-left: 4px solid var(--fail); padding: 8px 12px;
  border-radius: 4px; }
.player { max-width: 100%; outline: none; border: 1px solid var(--line); border-radius: 8px;
  padding: 8px; background: #fbfbfa; display: inline-block; }
.player:focus-visible, .player.active { border-color: var(--accent); }
.player img.frame { display: block; max-width: 100%; height: auto; border-radius: 4px; }
.player .controls { display: flex; align-items: center; gap: 6px; margin-top: 8px; flex-wrap: wrap; }
.player button { font: inherit; min-width: 36px; padding: 3px 8px; border: 1px solid #c8ced6;
  border-radius: 6px; background: #fff; cursor: pointer; }
.player button:hover { background: #eef3fa; }
.player input[type=range] { flex: 1; min-width: 160px; }
.player .time { font-variant-numeric: tabular-nums; color: var(--muted); font-size: 13px;
  min-width: 190px; }
.player .keys { color: var(--muted); font-size: 12px; margin-top: 4px; }
.sbs { display: grid; grid-template-columns: repeat(3, 1fr); gap: 8px; margin: 8px 0 16px; }
.sbs figure figcaption { text-align: center; }
details > summary { cursor: pointer; font-weight: 600; margin: 8px 0; }
footer { color: var(--muted); font-size: 13px; padding-bottom: 30px; }
)css";

const char* const kPageJs = R"js(
(function () {
  'use strict';
  const players = [];
  let active = null;

  function frameName(k, ext) { return 'frame_' + String(k).padStart(5, '0') + ext; }

  class Player {
    constructor(root) {
      this.root = root;
      this.dir = root.dataset.dir;
      this.ext = root.dataset.ext;
      this.count = Number(root.dataset.count);
      this.fps = Number(root.dataset.fps);
      this.t0 = Number(root.dataset.t0 || 0);
      this.img = root.querySelector('img.frame');
      this.slider = root.querySelector('input[type=range]');
      this.label = root.querySelector('.time');
      this.playButton = root.querySelector('button[data-act=play]');
      this.speed = root.querySelector('select.speed');
      this.k = 0;
      this.timer = null;
      this.preloaded = false;
      root.addEventListener('click', (e) => {
        this.activate();
        const b = e.target.closest('button');
        if (b) this.act(b.dataset.act);
      });
      root.addEventListener('keydown', (e) => this.key(e));
      this.slider.addEventListener('input', () => { this.pause(); this.show(Number(this.slider.value)); });
      this.speed.addEventListener('change', () => { if (this.timer) { this.pause(); this.play(); } });
      this.show(0);
    }
    src(k) { return this.dir + '/' + frameName(k, this.ext); }
    activate() {
      if (active) active.root.classList.remove('active');
      active = this;
      this.root.classList.add('active');
    }
    preload() {
      if (this.preloaded) return;
      this.preloaded = true;
      this.cache = [];
      for (let k = 0; k < this.count; ++k) { const im = new Image(); im.src = this.src(k); this.cache.push(im); }
    }
    show(k) {
      this.k = Math.max(0, Math.min(this.count - 1, k));
      const src = this.src(this.k);
      if (this.img.getAttribute('src') !== src) this.img.setAttribute('src', src);
      this.slider.value = String(this.k);
      const t = this.t0 + this.k / this.fps;
      this.label.textContent = 't = ' + t.toFixed(3) + ' s \u00b7 frame ' + (this.k + 1) + ' / ' + this.count;
      this.root.dataset.frame = String(this.k);
    }
    play() {
      if (this.timer) return;
      this.preload();
      if (this.k >= this.count - 1) this.show(0);
      const period = 1000 / (this.fps * Number(this.speed.value));
      this.timer = setInterval(() => {
        if (this.k >= this.count - 1) { this.pause(); return; }
        this.show(this.k + 1);
      }, period);
      this.playButton.textContent = '\u275a\u275a';
      this.playButton.title = 'pause (space)';
    }
    pause() {
      if (this.timer) clearInterval(this.timer);
      this.timer = null;
      this.playButton.textContent = '\u25b6';
      this.playButton.title = 'play (space)';
    }
    toggle() { if (this.timer) this.pause(); else this.play(); }
    faster(dir) {
      const i = this.speed.selectedIndex + dir;
      if (i < 0 || i >= this.speed.options.length) return;
      this.speed.selectedIndex = i;
      this.speed.dispatchEvent(new Event('change'));
    }
    act(a) {
      if (a === 'play') this.toggle();
      else if (a === 'prev') { this.pause(); this.show(this.k - 1); }
      else if (a === 'next') { this.pause(); this.show(this.k + 1); }
      else if (a === 'first') { this.pause(); this.show(0); }
      else if (a === 'last') { this.pause(); this.show(this.count - 1); }
    }
    key(e) {
      if (e.target.tagName === 'SELECT' || e.target.tagName === 'INPUT') {
        if (e.key !== ' ' && e.key !== 'k') return;
      }
      switch (e.key) {
        case ' ': case 'k': this.toggle(); break;
        case 'ArrowLeft': this.act('prev'); break;
        case 'ArrowRight': this.act('next'); break;
        case 'Home': this.act('first'); break;
        case 'End': this.act('last'); break;
        case '+': case '=': this.faster(1); break;
        case '-': this.faster(-1); break;
        default: return;
      }
      e.preventDefault();
      e.stopPropagation();
    }
  }

  document.addEventListener('keydown', (e) => {
    if (!active || e.defaultPrevented || e.altKey || e.ctrlKey || e.metaKey) return;
    if (['INPUT', 'SELECT', 'TEXTAREA', 'BUTTON'].includes(e.target.tagName)) return;
    active.key(e);
  });

  function loaded(src) {
    return new Promise((resolve) => {
      const im = new Image();
      im.onload = () => resolve(im.naturalWidth > 0);
      im.onerror = () => resolve(false);
      im.src = src;
    });
  }

  async function selftest() {
    if (document.readyState !== 'complete')
      await new Promise((r) => window.addEventListener('load', r));
    const result = { images: 0, broken: [], frames: 0, broken_frames: [], players: players.length };
    for (const im of document.images) {
      ++result.images;
      if (!im.complete || im.naturalWidth === 0) result.broken.push(im.getAttribute('src'));
    }
    for (const p of players)
      for (let k = 0; k < p.count; ++k) {
        ++result.frames;
        if (!(await loaded(p.src(k)))) result.broken_frames.push(p.src(k));
      }
    if (players.length) {
      const p = players[0];
      p.activate();
      p.play();
      await new Promise((r) => setTimeout(r, 400));
      p.pause();
      result.frame_after_play = p.k;
      result.shown_decoded = p.img.complete && p.img.naturalWidth > 0;
    }
    result.pass = result.broken.length === 0 && result.broken_frames.length === 0 &&
        (players.length === 0 || (result.frame_after_play > 0 && result.shown_decoded));
    const out = document.createElement('pre');
    out.id = 'selftest';
    out.textContent = JSON.stringify(result);
    document.body.appendChild(out);
    document.title = 'selftest: ' + (result.pass ? 'pass' : 'fail');
  }

  for (const root of document.querySelectorAll('.player')) players.push(new Player(root));
  if (players.length) players[0].activate();
  if (location.hash === '#selftest') selftest();
})();
)js";

}  // namespace biped9::report
