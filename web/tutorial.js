// The tutorial: training against the dummy, one instruction at a time —
// walk in, jab, uppercut, kick, guard, duck — each done once before the
// next, naming the key (or the on-screen button) for it. It only reads the
// core's state(): a lesson is done when player 1's action becomes the
// lesson's (the names of src/character/action.rs) or, for walking, when
// player 1's centre of mass has come WALK_M closer to the dummy.

const $ = (id) => document.getElementById(id);
export const WALK_M = 0.3;

// `buttons` are held together for the lesson (button_names()); `hold` says
// whether they are held or tapped. The move lesson's button is the one
// towards the dummy, known at its start.
export const LESSONS = [
  { id: 'move', say: 'Walk toward the dummy', buttons: ['toward'], hold: true },
  { id: 'jab', say: 'Jab', buttons: ['jab'] },
  { id: 'upper', say: 'Uppercut', buttons: ['upper'] },
  { id: 'kick', say: 'Kick', buttons: ['kick'] },
  { id: 'protect', say: 'Guard', buttons: ['protect'], hold: true },
  { id: 'duck', say: 'Duck under a punch', buttons: ['down', 'protect'], hold: true },
];

export class Tutorial {
  constructor() {
    this.index = -1;
  }

  get active() {
    return this.index >= 0;
  }

  get finished() {
    return this.index >= LESSONS.length;
  }

  get lesson() {
    return LESSONS[this.index] ?? null;
  }

  // Starts at the first lesson; `s` is the core's state().
  start(s) {
    this.index = 0;
    this.begin(s);
  }

  stop() {
    this.index = -1;
  }

  // Where the lesson starts from: player 1's place and the dummy's side.
  begin(s) {
    const [me, dummy] = s.fighters.map((f) => f.com[0]);
    this.from = me;
    this.toward = dummy >= me ? 'right' : 'left';
  }

  // The buttons of the current lesson, by name.
  buttons() {
    return this.lesson?.buttons.map((b) => (b === 'toward' ? this.toward : b)) ?? [];
  }

  done(s) {
    const f = s.fighters[0];
    if (this.lesson.id === 'move') return (f.com[0] - this.from) * (this.toward === 'right' ? 1 : -1) >= WALK_M;
    return f.action === this.lesson.id;
  }

  next(s) {
    this.index += 1;
    if (!this.finished) this.begin(s);
  }

  // Follows the state of a frame; true when the lesson changed.
  update(s) {
    if (!this.active || this.finished || !this.done(s)) return false;
    this.next(s);
    return true;
  }
}

// The tutorial's box on the page. `label(button)` names a button for this
// device (a key, or an on-screen button on a touch screen).
export class TutorialPanel {
  constructor(tutorial, label, { fightCpu, end }) {
    this.tutorial = tutorial;
    this.label = label;
    this.fightCpu = fightCpu;
    this.end = end;
  }

  wire(state) {
    $('tutorial-skip').onclick = () => {
      this.tutorial.next(state());
      this.render();
    };
    $('tutorial-end').onclick = () => this.end();
    $('tutorial-cpu').onclick = () => this.fightCpu();
  }

  render() {
    const t = this.tutorial;
    $('tutorial').hidden = !t.active;
    if (!t.active) return;
    const text = $('tutorial-text');
    $('tutorial-cpu').hidden = !t.finished;
    $('tutorial-skip').hidden = t.finished;
    $('tutorial-end').textContent = t.finished ? 'Keep training' : 'End tutorial';
    if (t.finished) {
      $('tutorial-count').textContent = 'Done';
      text.textContent = 'You can walk, jab, uppercut, kick, guard and duck. Now try them on the CPU.';
      return;
    }
    $('tutorial-count').textContent = `${t.index + 1} of ${LESSONS.length}`;
    const { say, hold } = t.lesson;
    const keys = t.buttons().map((b) => {
      const k = document.createElement('kbd');
      k.textContent = this.label(b);
      return k;
    });
    const joined = keys.flatMap((k, i) => (i ? [' and ', k] : [k]));
    const how = hold ? 'hold ' : 'press ';
    text.replaceChildren(`${say}: ${how}`, ...joined, keys.length > 1 ? ' together.' : '.');
  }
}
