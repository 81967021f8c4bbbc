// The fighters' scripts on the page: opening share links (#s=…&s2=…), the
// panel that edits, checks, saves and shares them. Parsing, checking and
// link encoding are the wasm core's (the same code as `knockabout script`);
// this file only moves text between it, the page and local storage. Text
// from a script or a link reaches the page as text only (textContent,
// input values), never as HTML.
import { check_script, default_script, script_link, script_from_link } from '../pkg/knockabout.js';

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
    $('script-apply').onclick = () => {
      if (!this.check()) return;
      const text = $('script-text').value;
      this.game.set_script(this.player(), text);
      this.texts[this.player()] = text;
      this.restart();
    };
    $('script-default').onclick = () => {
      $('script-text').value = default_script();
      this.check();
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
      if (text === undefined) return;
      $('script-text').value = text;
      this.check();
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
      $('script-text').value = await file.text();
      this.check();
    };
    this.refreshSaved();
  }
}
