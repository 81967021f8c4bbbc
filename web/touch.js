// Touch screens: player 1's on-screen pad (a d-pad on the left, the strikes
// and the guard on the right), shown during a match on a coarse pointer;
// Push only in training, the one mode where it acts. A touch-only device
// (a coarse pointer, no fine one, no hover) gets no keyboard hints: the
// <html> element gets the class `touch-only`, which hides every `.key`. A
// device with no pointer at all (a TV, a headless browser) keeps them.

const $ = (id) => document.getElementById(id);
const media = (q) => window.matchMedia(q).matches;

export const coarse = () => media('(pointer: coarse)');
export const touchOnly = () => coarse() && media('(hover: none)') && !media('(any-pointer: fine)');

export class Touch {
  constructor(input) {
    this.input = input;
  }

  wire() {
    document.documentElement.classList.toggle('touch', coarse());
    document.documentElement.classList.toggle('touch-only', touchOnly());
    for (const b of document.querySelectorAll('#touch [data-button]')) {
      const set = (down) => (e) => {
        e.preventDefault();
        this.input.setTouch(b.dataset.button, down);
      };
      b.addEventListener('pointerdown', set(true));
      for (const ev of ['pointerup', 'pointercancel', 'pointerleave']) b.addEventListener(ev, set(false));
    }
  }

  // The pad shows on a coarse pointer while a match is played (not while a
  // replay is watched: it holds its own buttons).
  show(playing, mode) {
    $('touch').hidden = !(playing && coarse());
    $('touch').classList.toggle('training', mode === 'training');
  }

  // The on-screen button's text for `name` (the tutorial names it).
  static label(name) {
    return document.querySelector(`#touch [data-button="${name}"]`)?.textContent ?? name;
  }
}
