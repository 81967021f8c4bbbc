// Players' held buttons from the keyboard (by KeyboardEvent.code, so the
// layout does not matter), gamepads (polled every frame) and touch buttons.
// A mask has bit i set for button_names()[i] held.

// Button name → key codes, per player.
export const KEYS = [
  { left: ['KeyA'], right: ['KeyD'], up: ['KeyW'], down: ['KeyS'],
    jab: ['KeyF'], upper: ['KeyG'], kick: ['KeyV'], protect: ['KeyC'], push: ['KeyE'] },
  { left: ['ArrowLeft'], right: ['ArrowRight'], up: ['ArrowUp'], down: ['ArrowDown'],
    jab: ['KeyJ'], upper: ['KeyK'], kick: ['KeyM'], protect: ['KeyN'], push: ['KeyU'] },
];

// The standard gamepad mapping: button index → button name.
const PAD_BUTTONS = { 12: 'up', 13: 'down', 14: 'left', 15: 'right', 0: 'jab', 2: 'upper', 1: 'kick', 3: 'protect', 5: 'push' };
const STICK = 0.5;

export class Input {
  constructor(names) {
    this.bit = Object.fromEntries(names.map((n, i) => [n, 1 << i]));
    this.codes = KEYS.map((map) => {
      const byCode = new Map();
      for (const [name, codes] of Object.entries(map)) for (const c of codes) byCode.set(c, this.bit[name]);
      return byCode;
    });
    this.held = new Set();
    // Keys and touch buttons pressed since the last poll: a tap let go
    // within one frame still counts as held for that frame (a tapped strike
    // then plays out).
    this.pressed = new Set();
    this.touch = 0;
    this.touchPressed = 0;
  }

  // True when the code belongs to a player (so the page should not scroll).
  keyDown(code) {
    this.held.add(code);
    this.pressed.add(code);
    return this.codes.some((m) => m.has(code));
  }

  keyUp(code) {
    this.held.delete(code);
  }

  // Forget everything held, so no key sticks down across a pause.
  release() {
    this.held.clear();
    this.pressed.clear();
    this.touch = 0;
    this.touchPressed = 0;
  }

  // Player 1's touch button `name` pressed or let go.
  setTouch(name, down) {
    this.touch = down ? this.touch | this.bit[name] : this.touch & ~this.bit[name];
    if (down) this.touchPressed |= this.bit[name];
  }

  // The two players' masks right now (polled once a frame).
  masks() {
    const masks = this.codes.map((byCode) => {
      let m = 0;
      for (const code of [...this.held, ...this.pressed]) m |= byCode.get(code) ?? 0;
      return m;
    });
    this.pressed.clear();
    masks[0] |= this.touch | this.touchPressed;
    this.touchPressed = 0;
    const pads = navigator.getGamepads ? navigator.getGamepads() : [];
    for (let p = 0; p < 2; p++) {
      const pad = pads[p];
      if (!pad) continue;
      for (const [i, name] of Object.entries(PAD_BUTTONS)) if (pad.buttons[i]?.pressed) masks[p] |= this.bit[name];
      const [x = 0, y = 0] = pad.axes;
      if (x < -STICK) masks[p] |= this.bit.left;
      if (x > STICK) masks[p] |= this.bit.right;
      if (y < -STICK) masks[p] |= this.bit.up;
      if (y > STICK) masks[p] |= this.bit.down;
    }
    return masks;
  }

  // Whether either pad's start button is down (it pauses, like Escape).
  padStart() {
    const pads = navigator.getGamepads ? navigator.getGamepads() : [];
    return [pads[0], pads[1]].some((pad) => pad?.buttons[9]?.pressed);
  }
}

// Key names for the help overlay.
export function keyLabel(code) {
  return code.replace(/^Key/, '').replace(/^Arrow(.*)/, (_, d) => ({ Left: '←', Right: '→', Up: '↑', Down: '↓' })[d]);
}
