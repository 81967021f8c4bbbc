// The HUD's text over the canvas: the players' labels and round pips, the
// clock, the mode and the referee's call ("Round 2", "KO — player 1"). All
// of it from the core's state(); names go in as text, never as HTML.

const $ = (id) => document.getElementById(id);
const CALLS = { ko: 'KO', time: 'Time', ring_out: 'Ring out' };
// Below this width the labels say "P1" instead of "Player 1".
const narrow = window.matchMedia('(max-width: 600px)');

// Sets an element's text only when it changed (no layout work each frame).
function text(el, value) {
  if (el.textContent !== value) el.textContent = value;
}

// The call for the match's phase: the round at its intro, how it ended after.
export function call(m) {
  if (m?.phase === 'intro') return `Round ${m.round}`;
  if (m?.phase === 'round_over') return `${CALLS[m.how] ?? m.how}${m.winner === null ? ' — a draw' : ` — player ${m.winner + 1}`}`;
  return '';
}

// `s` is the core's state(); `vs` names the mode; `seconds` is the clock
// in training, which has no match.
export function updateHud(s, vs, seconds) {
  const m = s.match;
  s.fighters.forEach((f, i) => {
    const side = document.querySelector(`.side.p${i + 1}`);
    text(side.querySelector('.label'), `${narrow.matches ? 'P' : 'Player '}${i + 1} · ${f.name}`);
    // Two pips, filled for the rounds won; none in training.
    side.querySelector('.pips').hidden = !m;
    side.querySelectorAll('.pips i').forEach((pip, k) => pip.classList.toggle('won', Boolean(m) && k < m.rounds[i]));
  });
  text($('clock'), m ? String(Math.ceil(m.seconds_left)) : `${seconds.toFixed(1)} s`);
  text($('mode'), m ? `${vs} · round ${m.round}` : vs);
  const c = s.rewind ? 'KO — replay' : call(m);
  text($('call'), c);
  $('call').hidden = !c;
}
