// The style sheet and the script that index.html carries inline (the report folder works from
// disk, without network): the animation player and the browser self-test.
#pragma once

namespace biped9::report {

extern const char* const kPageCss;

// Players: every <div class="player" data-dir="frames/NAME" data-count="N" data-fps="F"
// data-t0="T"> with an <img class="frame">, buttons data-act = first, prev, play, next, last,
// an <input type="range"> and a <select class="speed">. Keys (on the player last used):
// space or k play/pause, ← → step, Home End, + − speed. With the URL hash #selftest the page
// checks itself once loaded (every <img> decoded, every frame file loads, the first player
// advances when played) and appends <pre id="selftest"> with the result as JSON.
extern const char* const kPageJs;

}  // namespace biped9::report
