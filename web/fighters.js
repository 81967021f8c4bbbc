// The fighters' scripts on the page: opening share links (#s=…&s2=…), the
// panel that edits, checks, saves and shares them. Parsing, checking and
// link encoding are the wasm core's (the same code as `knockabout script`);
// this file only moves text between it, the page and local storage. Text
// from a script or a link reaches the page as text only (textContent,
// input values), never as HTML.
import { check_script, default_script, script_fields, script_link, script_from_link, script_set } from '../pkg/knockabout.js';

const STORE = 'knockabout.scripts';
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
  // the scripts set; `notice(text)` shows a message that does not stop play.
  constructor(game, restart, notice) {
    this.game = game;
    this.restart = restart;
    this.notice = notice;
    // The text each player's fighter came from (null: the default fighter).
    this.texts = [null, null];
    // The editor's earlier and undone texts.
    this.undone = [];
    this.history = [];
  }

  // Replaces the editor's text, keeping the old one to undo.
  setText(text) {
    const old = $('script-text').value;
    if (old === text) return;
    this.history.push(old);
    this.undone = [];
    $('script-text').value = text;
    this.check();
  }

  // Applies the editor's text to the chosen player: the session restarts with it.
  apply() {
    if (!this.check()) return false;
    const text = $('script-text').value;
    this.game.set_script(this.player(), text);
    this.texts[this.player()] = text;
    this.restart();
    return true;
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
      const set = (value) => {
        try {
          this.setText(script_set($('script-text').value, f.key, Number(value)));
          this.apply();
        } catch (e) {
          this.notice(e?.message ?? String(e));
        }
        this.showNumbers();
      };
      slider.addEventListener('input', () => { number.value = slider.value; });
      slider.addEventListener('change', () => set(slider.value));
      number.addEventListener('change', () => set(number.value));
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
    $('script-text').value = this.texts[this.player()] ?? default_script();
    this.check();
    this.showNumbers();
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

  wire() {
    $('script-player').onchange = () => this.show();
    $('script-text').addEventListener('input', () => this.check());
    $('script-apply').onclick = () => this.apply();
    $('script-default').onclick = () => this.setText(default_script());
    $('numbers').addEventListener('toggle', () => this.showNumbers());
    $('number-filter').addEventListener('input', () => this.showNumbers());
    $('script-undo').onclick = () => {
      if (!this.history.length) return;
      this.undone.push($('script-text').value);
      $('script-text').value = this.history.pop();
      if (this.apply()) this.showNumbers();
    };
    $('script-redo').onclick = () => {
      if (!this.undone.length) return;
      this.history.push($('script-text').value);
      $('script-text').value = this.undone.pop();
      if (this.apply()) this.showNumbers();
    };
    $('script-share').onclick = async () => {
      const link = this.shareLink();
      $('script-link').value = link;
      let copied = false;
      try {
        await navigator.clipboard.writeText(link);
        copied = true;
      } catch { /* no clipboard here: the link is in the box to copy */ }
      $('script-link-length').textContent = `${link.length} characters${copied ? ', copied' : ''}`
        + (link.length > 2000 ? ' — longer than some chat apps keep' : '');
    };
    $('script-save').onclick = () => {
      const name = $('script-name').value.trim();
      if (!name) return this.notice('Give the script a name to save it under.');
      const all = saved();
      all[name] = $('script-text').value;
      if (!store(all)) return this.notice('This browser would not save the script (storage is off or full).');
      this.refreshSaved(name);
    };
    $('script-load').onclick = () => {
      const text = saved()[$('script-saved').value];
      if (text !== undefined) this.setText(text);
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
      const blob = new Blob([$('script-text').value], { type: 'text/plain' });
      const a = document.createElement('a');
      a.href = URL.createObjectURL(blob);
      a.download = `${($('script-name').value.trim() || 'fighter').replace(/[^\w.-]+/g, '_')}.toml`;
      a.click();
      URL.revokeObjectURL(a.href);
    };
    $('script-import').onchange = async (e) => {
      const file = e.target.files?.[0];
      if (!file) return;
      if (file.size > 64 * 1024) return this.notice('That file is over 64 KiB: not a fighter script.');
      this.setText(await file.text());
    };
    this.refreshSaved();
  }
}
