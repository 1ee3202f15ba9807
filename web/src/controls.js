// Keyboard shortcuts and the actions behind every control (buttons call the same actions).
// Kept apart from the DOM so that the mapping and the effects are tested headless.

/// One entry per shortcut group; `keys` are KeyboardEvent.key values, with "Shift+" for the
/// shifted arrows. The help overlay is generated from this table.
export const SHORTCUTS = Object.freeze([
  { keys: [' '], label: 'Space', action: 'toggle', help: 'play / pause' },
  { keys: ['ArrowRight', '.'], label: '→', action: 'stepForward', help: 'one frame forward' },
  { keys: ['ArrowLeft', ','], label: '←', action: 'stepBack', help: 'one frame back' },
  { keys: ['Shift+ArrowRight'], label: 'Shift →', action: 'skipForward', help: '10 s forward' },
  { keys: ['Shift+ArrowLeft'], label: 'Shift ←', action: 'skipBack', help: '10 s back' },
  { keys: ['+', '=', 'ArrowUp'], label: '+ / ↑', action: 'faster', help: 'faster' },
  { keys: ['-', '_', 'ArrowDown'], label: '− / ↓', action: 'slower', help: 'slower' },
  { keys: ['Home'], label: 'Home', action: 'start', help: 'first frame' },
  { keys: ['End'], label: 'End', action: 'end', help: 'last frame' },
  { keys: ['g'], label: 'g', action: 'nextGoal', help: 'next goal' },
  { keys: ['G'], label: 'Shift g', action: 'prevGoal', help: 'previous goal' },
  { keys: ['k'], label: 'k', action: 'nextKickOff', help: 'next kick-off' },
  { keys: ['K'], label: 'Shift k', action: 'prevKickOff', help: 'previous kick-off' },
  { keys: ['n', 'PageDown'], label: 'n / PgDn', action: 'nextMode', help: 'next play-mode change' },
  { keys: ['p', 'PageUp'], label: 'p / PgUp', action: 'prevMode', help: 'previous play-mode change' },
  { keys: ['z'], label: 'z', action: 'zoomIn', help: 'zoom in' },
  { keys: ['x'], label: 'x', action: 'zoomOut', help: 'zoom out' },
  { keys: ['0'], label: '0', action: 'resetZoom', help: 'whole field' },
  { keys: ['f'], label: 'f', action: 'follow', help: 'camera follows the ball' },
  { keys: ['o'], label: 'o', action: 'offside', help: 'offside lines' },
  { keys: ['v'], label: 'v', action: 'cones', help: 'view cones' },
  { keys: ['t'], label: 't', action: 'trail', help: 'ball trail' },
  { keys: ['s'], label: 's', action: 'stamina', help: 'stamina bars' },
  { keys: ['d'], label: 'd', action: 'decision', help: 'decision overlay' },
  { keys: ['i'], label: 'i', action: 'interpolate', help: 'smooth motion (interpolation)' },
  { keys: ['r'], label: 'r', action: 'flip', help: 'turn the field round' },
  { keys: ['?', 'h'], label: '? / h', action: 'help', help: 'this help' },
  { keys: ['Escape'], label: 'Esc', action: 'closeHelp', help: 'close help / deselect' },
]);

const KEY_TO_ACTION = new Map();
for (const s of SHORTCUTS) for (const k of s.keys) KEY_TO_ACTION.set(k, s.action);

/// The action for a keyboard event, or null. Ignores keys with Ctrl/Alt/Meta (browser
/// shortcuts stay the browser's) and keys typed into form fields.
export function actionForKey(ev) {
  if (ev.ctrlKey || ev.altKey || ev.metaKey) return null;
  const tag = ev.target && ev.target.tagName;
  if (tag === 'INPUT' && ev.target.type !== 'range' && ev.target.type !== 'checkbox') return null;
  if (tag === 'SELECT' || tag === 'TEXTAREA') return null;
  let key = ev.key;
  if (ev.shiftKey && (key === 'ArrowRight' || key === 'ArrowLeft')) key = `Shift+${key}`;
  return KEY_TO_ACTION.get(key) ?? null;
}

export const SKIP_FRAMES = 100; // 10 s of game time

/// Applies an action. `ctx` = { model, camera, renderer, ui } where ui may offer toggleHelp(),
/// closeHelp(), deselect(); returns true when the action was known.
export function applyAction(action, ctx) {
  const { model, camera, renderer, ui = {} } = ctx;
  const opt = renderer ? renderer.options : {};
  switch (action) {
    case 'toggle': model.toggle(); break;
    case 'play': model.play(); break;
    case 'pause': model.pause(); break;
    case 'stepForward': model.step(1); break;
    case 'stepBack': model.step(-1); break;
    case 'skipForward': model.seek(Math.floor(model.t) + SKIP_FRAMES); break;
    case 'skipBack': model.seek(Math.ceil(model.t) - SKIP_FRAMES); break;
    case 'faster': model.faster(); break;
    case 'slower': model.slower(); break;
    case 'start': model.seek(0); break;
    case 'end': model.pause(); model.seek(model.last); break;
    case 'nextGoal': model.jump('goals', 1); break;
    case 'prevGoal': model.jump('goals', -1); break;
    case 'nextKickOff': model.jump('kickOffs', 1); break;
    case 'prevKickOff': model.jump('kickOffs', -1); break;
    case 'nextMode': model.jump('modeChanges', 1); break;
    case 'prevMode': model.jump('modeChanges', -1); break;
    case 'zoomIn': camera.zoomIn(); break;
    case 'zoomOut': camera.zoomOut(); break;
    case 'resetZoom': camera.resetZoom(); camera.follow = false; break;
    case 'follow':
      camera.follow = !camera.follow;
      if (camera.follow && camera.zoom < 2) camera.setZoom(2.5);
      break;
    case 'offside': opt.offside = !opt.offside; break;
    case 'cones': opt.cones = !opt.cones; break;
    case 'trail': opt.trail = !opt.trail; break;
    case 'stamina': opt.stamina = !opt.stamina; break;
    case 'decision': opt.decision = !opt.decision; break;
    case 'interpolate': model.interpolate = !model.interpolate; break;
    case 'flip': camera.flip = !camera.flip; break;
    case 'help': if (ui.toggleHelp) ui.toggleHelp(); break;
    case 'closeHelp':
      if (ui.closeHelp) ui.closeHelp();
      if (renderer) renderer.selected = null;
      break;
    default: return false;
  }
  model.emit('view');
  return true;
}
