// Replays on the page: saved as a file or shared as a link (#r=…) from the
// results screen, watched from a file (the title screen) or from a link
// the page was opened with. Encoding, checking and playing them are the
// core's (Game.replay, Game.replay_link, replay_from_link, Game.watch);
// this file moves their text between it, files and the address. What a
// replay carries reaches the page as text only.
import { replay_from_link } from '../pkg/knockabout.js';
import { copyText, downloadText } from './share.js';

const $ = (id) => document.getElementById(id);
// Files over this are not read: no replay is near it.
const MAX_FILE = 4 * 1024 * 1024;

export class Replays {
  // `game` is the wasm Game; `watch(text)` starts watching a replay's JSON
  // (throwing why not); `notice(text)` shows a message that does not stop play.
  constructor(game, watch, notice) {
    this.game = game;
    this.watch = watch;
    this.notice = notice;
  }

  wire(mode) {
    $('replay-save').onclick = () => this.save(mode());
    $('replay-share').onclick = () => this.copyLink();
    $('replay-open').onchange = (e) => this.openFile(e.target.files?.[0]);
  }

  // The results screen starts with no link shown.
  reset() {
    $('replay-link').hidden = true;
    $('replay-link').value = '';
    $('replay-link-note').textContent = '';
    $('replay-save').classList.remove('suggest');
  }

  save(mode) {
    let text;
    try {
      text = this.game.replay();
    } catch (e) {
      return this.notice(e?.message ?? String(e));
    }
    downloadText(text, 'application/json', `knockabout-${mode}-replay.json`);
  }

  // The session as a link on this page's own address, into the box and the
  // clipboard; one too long for a link says so and points at Save replay.
  async copyLink() {
    this.reset();
    let fragment;
    try {
      fragment = this.game.replay_link();
    } catch (e) {
      $('replay-link-note').textContent = `No link: ${e?.message ?? e}.`;
      $('replay-save').classList.add('suggest');
      $('replay-save').focus();
      return;
    }
    const link = `${location.origin}${location.pathname}${fragment}`;
    $('replay-link').value = link;
    $('replay-link').hidden = false;
    const copied = await copyText(link);
    $('replay-link-note').textContent = `${link.length} characters${copied ? ', copied' : ''}`;
  }

  // Watches the replay a `#r=` fragment carries; a bad one leaves a notice
  // and the page on the title. False when the fragment holds no replay.
  openLink(hash) {
    if (!hash.startsWith('#r=')) return false;
    try {
      this.watch(replay_from_link(hash.slice(3)));
      return true;
    } catch (e) {
      this.notice(`The replay in this link cannot be played: ${e?.message ?? e}\nYour saved scripts are untouched.`);
      return false;
    }
  }

  async openFile(file) {
    if (!file) return;
    if (file.size > MAX_FILE) return this.notice('That file is over 4 MiB: not a replay.');
    try {
      this.watch(await file.text());
    } catch (e) {
      this.notice(`That replay cannot be played: ${e?.message ?? e}`);
    }
  }
}
