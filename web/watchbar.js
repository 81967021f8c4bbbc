// The bar shown while a replay is watched: pause and play, slow motion (a
// quarter of the speed), one tick at a time while paused, back to the
// title. It only changes how many ticks the page runs each frame (the
// FixedStep's rate and hold); the replay itself is the core's.

const $ = (id) => document.getElementById(id);
export const SLOW = 0.25;

export class WatchBar {
  // `step` is the page's FixedStep; `hz` the core's ticks per second.
  constructor(step, hz) {
    this.step = step;
    this.hz = hz;
  }

  wire() {
    $('watch-play').onclick = () => this.setHeld(!this.step.held);
    $('watch-slow').onclick = () => this.setSlow(this.step.rate === 1);
    $('watch-step').onclick = () => this.step.held && this.step.stepOnce();
  }

  setHeld(on) {
    this.step.hold(on);
    $('watch-play').textContent = on ? 'Play' : 'Pause';
    $('watch-step').disabled = !on;
  }

  setSlow(on) {
    this.step.setRate(on ? SLOW : 1);
    $('watch-slow').classList.toggle('on', on);
    $('watch-slow').setAttribute('aria-pressed', String(on));
  }

  // Back to full speed, running: for every new match or replay.
  reset() {
    this.setHeld(false);
    this.setSlow(false);
  }

  // Shown while the match screen shows a replay (`s.watching` not null).
  update(s, screen) {
    const w = s.watching;
    $('watch').hidden = !(w && screen === 'match');
    if (!w) return;
    const at = `${(s.tick / this.hz).toFixed(2)} / ${(w.ticks / this.hz).toFixed(2)} s${w.done ? ' · the end' : ''}`;
    if ($('watch-time').textContent !== at) $('watch-time').textContent = at;
  }
}
