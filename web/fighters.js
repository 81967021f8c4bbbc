// The fighters' scripts on the page: opening share links (#s=…&s2=…), the
// panel that edits, checks, saves and shares them. Parsing, checking and
// link encoding are the wasm core's (the same code as `knockabout script`);
// this file only moves text between it, the page and local storage. Text
// from a script or a link reaches the page as text only (textContent,
// input values), never as HTML. In training, edits reach the live fighter
// as they are made (Game.set_script_live); elsewhere Apply restarts.
import { action_names, check_script, default_script, script_fields, script_link, script_from_link, script_set } from '../pkg/knockabout.js';
import { Debounce, poseOf } from './editing.js';
import { copyText, downloadText } from './share.js';

const STORE = 'knockabout.scripts';
// A run of edits settles this long before it reaches the live fighter, ms.
const LIVE_MS = 150;
const $ = (id) => document.getElementById(id);

// Saved scripts, {name: text}; an unreadable store reads as empty and is
// never overwritten except by the player's own Save, Rename or Delete.
function saved() {
  try {
    const value = JSON.parse(localStorage.getItem(STORE) ?? '{}');
    return value && typeof value === 'object' && !Array.isArray(value) ? value : {};
  } catch {
    return {};
  }
}

function store(all) {
  try {
    localStorage.setItem(STORE, JSON.stringify(all));
    return true;
  } catch {
    return false;
  }
}

export class Fighters {
  // `game` is the wasm Game; `restart()` starts the current mode over with
  // the scripts set; `notice(text)` shows a message that does not stop play;
  // `live()` says whether edits reach the fighter at once (training).
  constructor(game, restart, notice, live) {
    this.game = game;
    this.restart = restart;
    this.notice = notice;
    this.live = live;
    // The text each player's fighter came from (null: the default fighter).
    this.texts = [null, null];
    // The editor's earlier and undone texts, and the number the last edit
    // set (a run of edits to one number is one step to undo).
    this.undone = [];
    this.history = [];
    this.lastKey = null;
    // The live change waiting for a run of edits to settle.
    this.pending = new Debounce(LIVE_MS);
    // The key pose whose angles are being edited (its ghost shown), or null.
    this.pose = null;
  }

  // Replaces the editor's text, keeping the old one to undo; `key` names
  // the number set, if that is all that changed.
  setText(text, key = null) {
    const old = $('script-text').value;
    if (old === text) return;
    if (key === null || key !== this.lastKey) this.history.push(old);
    this.lastKey = key;
    this.undone = [];
    $('script-text').value = text;
    this.check();
  }

  // Applies the editor's text to the chosen player: the session restarts with it.
  apply() {
    this.pending.cancel();
    if (!this.check()) return false;
    const text = $('script-text').value;
    this.game.set_script(this.player(), text);
    this.texts[this.player()] = text;
    this.restart();
    return true;
  }

  // The editor's text to `player`'s fighter at once, rebuilt where it
  // stands (training only): true when it got there.
  applyLive(player = this.player()) {
    if (!this.live() || !this.check()) return false;
    const text = $('script-text').value;
    try {
      this.game.set_script_live(player, text);
    } catch (e) {
      $('script-live').textContent = e?.message ?? String(e);
      return false;
    }
    this.texts[player] = text;
    // A strike's pose shows only while it is thrown: throw it again.
    if (this.pose && player === this.player()) this.showPose(this.pose);
    return true;
  }

  // After an edit: in training the chosen player's fighter takes it once
  // the edits pause; elsewhere it waits for Apply and restart.
  edited() {
    const player = this.player();
    if (this.live()) this.pending.later(() => this.applyLive(player));
  }

  // Key pose `pose` being edited: in training the chosen fighter plays the
  // action that uses it (holds it, or throws the strike) with its target
  // pose drawn as a ghost over the body.
  showPose(pose) {
    this.pose = pose;
    const note = $('pose-note');
    if (!this.live()) {
      this.game.set_ghost(undefined);
      note.textContent = 'In training the fighter takes this pose, its target drawn over it.';
      return;
    }
    const player = this.player();
    const action = this.game.pose_action(player, pose);
    if (!action) {
      this.game.set_ghost(undefined);
      note.textContent = `${pose} is a get-up pose: no action plays it.`;
      return;
    }
    this.game.act(player, action);
    this.game.set_ghost(player);
    note.textContent = `Player ${player + 1} plays ${action}; the pale ghost is its target pose.`;
  }

  // No pose being edited: the ghost goes, and its note.
  hidePose() {
    this.pose = null;
    this.game.set_ghost(undefined);
    $('pose-note').textContent = '';
  }

  // Sliders and number fields for the numbers whose key has the filter in it.
  showNumbers() {
    const list = $('number-list');
    if (!$('numbers').open) return list.replaceChildren();
    let fields;
    try {
      fields = JSON.parse(script_fields($('script-text').value));
    } catch {
      const p = document.createElement('p');
      p.textContent = 'Fix the script first.';
      return list.replaceChildren(p);
    }
    const filter = $('number-filter').value.trim();
    const shown = fields.filter((f) => f.key.includes(filter)).slice(0, 60);
    if (this.pose && !shown.some((f) => poseOf(f.key) === this.pose)) this.hidePose();
    list.replaceChildren(...shown.flatMap((f) => {
      const label = document.createElement('label');
      label.textContent = f.key;
      label.title = f.key;
      label.htmlFor = `n-${f.key}`;
      const slider = document.createElement('input');
      Object.assign(slider, { type: 'range', id: `n-${f.key}`, min: f.lo, max: f.hi, step: (f.hi - f.lo) / 200, value: f.value });
      const number = document.createElement('input');
      Object.assign(number, { type: 'number', min: f.lo, max: f.hi, step: 'any', value: f.value });
      number.setAttribute('aria-label', `${f.key}, ${f.lo} to ${f.hi}`);
      // The number into the script; false (the list redrawn) when refused.
      const set = (value) => {
        try {
          this.setText(script_set($('script-text').value, f.key, Number(value)), f.key);
          return true;
        } catch (e) {
          this.notice(e?.message ?? String(e));
          this.showNumbers();
          return false;
        }
      };
      // Live: into the script at once, and the fighter takes it once the
      // moves pause (the list stays as it is, keeping the focus); else
      // Apply and restart's path when the move ends.
      const changed = (value, done) => {
        if (this.live()) {
          if (set(value)) this.edited();
        } else if (done && set(value)) {
          this.apply();
        }
      };
      slider.addEventListener('input', () => { number.value = slider.value; changed(slider.value, false); });
      slider.addEventListener('change', () => changed(slider.value, true));
      number.addEventListener('change', () => { slider.value = number.value; changed(number.value, true); });
      const pose = poseOf(f.key);
      if (pose) {
        for (const input of [slider, number]) {
          input.dataset.pose = pose;
          input.addEventListener('focus', () => pose !== this.pose && this.showPose(pose));
        }
      }
      return [label, slider, number];
    }));
  }

  // Opens the fighters a share link carries. A bad one is reported and
  // leaves that player on the default fighter; nothing is saved.
  openLink(hash) {
    const params = new URLSearchParams(hash.replace(/^#/, ''));
    ['s', 's2'].forEach((key, player) => {
      const value = params.get(key);
      if (value === null) return;
      try {
        const text = script_from_link(value);
        this.game.set_script(player, text);
        this.texts[player] = text;
      } catch (e) {
        this.notice(`Player ${player + 1}'s fighter from this link could not be opened: ${e?.message ?? e}\n`
          + 'Playing the default fighter instead; your saved scripts are untouched.');
      }
    });
  }

  // A link to this page that opens both fighters as they are now.
  shareLink() {
    const [a, b] = this.texts;
    const parts = [];
    if (a !== null || b !== null) parts.push(`s=${script_link(a ?? default_script())}`);
    if (b !== null) parts.push(`s2=${script_link(b)}`);
    return `${location.origin}${location.pathname}${parts.length ? `#${parts.join('&')}` : ''}`;
  }

  player() {
    return Number($('script-player').value);
  }

  // Shows player's script in the editor (the default fighter written out
  // in full when it has none).
  show() {
    this.pending.flush();
    this.hidePose();
    $('script-text').value = this.texts[this.player()] ?? default_script();
    this.check();
    this.showNumbers();
    this.update();
  }

  // The panel closes: a waiting edit lands, the ghost goes.
  hide() {
    this.pending.flush();
    this.hidePose();
  }

  // Says whether edits are live (the session may have changed mode).
  update() {
    $('script-live').textContent = this.live()
      ? `Live: edits reach player ${this.player() + 1}'s fighter as you make them.`
      : 'Edits apply when you press Apply and restart (live in training).';
    if (this.pose && !this.live()) this.hidePose();
  }

  // The parser's verdict on the editor's text, as it is typed.
  check() {
    const error = check_script($('script-text').value);
    $('script-error').textContent = error || 'ok';
    $('script-error').classList.toggle('good', !error);
    return !error;
  }

  refreshSaved(select) {
    const list = $('script-saved');
    list.replaceChildren(...Object.keys(saved()).sort().map((name) => {
      const option = document.createElement('option');
      option.value = name;
      option.textContent = name;
      return option;
    }));
    if (select !== undefined) list.value = select;
  }

  // A text from elsewhere (Default, Load, Import) into the editor.
  replaceText(text) {
    this.setText(text);
    this.showNumbers();
    this.edited();
  }

  wire() {
    // A waiting edit lands on the player it was made for, before the switch.
    $('script-player').onchange = () => this.show();
    $('script-text').addEventListener('input', () => {
      this.lastKey = null;
      if (this.check()) this.edited();
    });
    $('script-apply').onclick = () => this.apply();
    $('script-default').onclick = () => this.replaceText(default_script());
    $('numbers').addEventListener('toggle', () => this.showNumbers());
    $('number-filter').addEventListener('input', () => this.showNumbers());
    // Leaving the pose fields hides the ghost.
    $('number-list').addEventListener('focusout', (e) => {
      if (!e.relatedTarget?.dataset?.pose) this.hidePose();
    });
    $('script-action').replaceChildren(...action_names().map((name) => {
      const option = document.createElement('option');
      option.textContent = name;
      return option;
    }));
    $('script-act').onclick = () => {
      try {
        this.game.act(this.player(), $('script-action').value);
        this.update();
      } catch (e) {
        $('script-live').textContent = e?.message ?? String(e);
      }
    };
    const step = (from, to) => {
      this.pending.flush();
      if (!from.length) return;
      this.lastKey = null;
      to.push($('script-text').value);
      $('script-text').value = from.pop();
      if (this.live() ? this.applyLive() : this.apply()) this.showNumbers();
    };
    $('script-undo').onclick = () => step(this.history, this.undone);
    $('script-redo').onclick = () => step(this.undone, this.history);
    $('script-share').onclick = async () => {
      this.pending.flush();
      const link = this.shareLink();
      $('script-link').value = link;
      const copied = await copyText(link);
      $('script-link-length').textContent = `${link.length} characters${copied ? ', copied' : ''}`
        + (link.length > 2000 ? ' — longer than some chat apps keep' : '');
    };
    $('script-save').onclick = () => {
      this.pending.flush();
      const name = $('script-name').value.trim();
      if (!name) return this.notice('Give the script a name to save it under.');
      const all = saved();
      all[name] = $('script-text').value;
      if (!store(all)) return this.notice('This browser would not save the script (storage is off or full).');
      this.refreshSaved(name);
    };
    $('script-load').onclick = () => {
      const text = saved()[$('script-saved').value];
      if (text !== undefined) this.replaceText(text);
    };
    $('script-rename').onclick = () => {
      const from = $('script-saved').value;
      const to = $('script-name').value.trim();
      const all = saved();
      if (!(from in all) || !to || to === from) return this.notice('Pick a saved script and type its new name.');
      all[to] = all[from];
      delete all[from];
      if (store(all)) this.refreshSaved(to);
    };
    $('script-delete').onclick = () => {
      const all = saved();
      const name = $('script-saved').value;
      if (!(name in all)) return;
      delete all[name];
      if (store(all)) this.refreshSaved();
    };
    $('script-export').onclick = () => {
      this.pending.flush();
      const name = `${($('script-name').value.trim() || 'fighter').replace(/[^\w.-]+/g, '_')}.toml`;
      downloadText($('script-text').value, 'text/plain', name);
    };
    $('script-import').onchange = async (e) => {
      const file = e.target.files?.[0];
      if (!file) return;
      if (file.size > 64 * 1024) return this.notice('That file is over 64 KiB: not a fighter script.');
      this.replaceText(await file.text());
    };
    this.refreshSaved();
  }
}
