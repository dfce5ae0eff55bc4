#include "frontends/window/view_script_player.h"

#include <SDL2/SDL.h>
#include <cmath>

namespace facet {

namespace {

using Kind = ScriptEvent::Kind;

bool isBarrier(Kind kind) {
    return kind == Kind::Wait || kind == Kind::Screenshot || kind == Kind::WindowScreenshot;
}

struct Pusher {
    ScriptPlayer& player;
    Uint32 windowId;
    Uint16 mod;

    SDL_Event make(Uint32 type) const {
        SDL_Event e;
        SDL_zero(e);
        e.type = type;
        e.common.timestamp = SDL_GetTicks();
        return e;
    }

    void push(SDL_Event& e) const {
        if (SDL_PushEvent(&e) != 1 && e.type == SDL_DROPFILE) SDL_free(e.drop.file);
    }

    void move(glm::ivec2 to) {
        SDL_Event e = make(SDL_MOUSEMOTION);
        e.motion.windowID = windowId;
        e.motion.state = player.buttonMask;
        e.motion.x = to.x;
        e.motion.y = to.y;
        e.motion.xrel = to.x - player.cursor.x;
        e.motion.yrel = to.y - player.cursor.y;
        player.cursor = to;
        push(e);
    }

    void moveIfElsewhere(const std::optional<glm::ivec2>& at) {
        if (at && *at != player.cursor) move(*at);
    }

    void button(Uint8 which, bool down, Uint8 clicks) {
        SDL_Event e = make(down ? SDL_MOUSEBUTTONDOWN : SDL_MOUSEBUTTONUP);
        e.button.windowID = windowId;
        e.button.button = which;
        e.button.state = down ? SDL_PRESSED : SDL_RELEASED;
        e.button.clicks = clicks;
        e.button.x = player.cursor.x;
        e.button.y = player.cursor.y;
        if (down)
            player.buttonMask |= SDL_BUTTON(which);
        else
            player.buttonMask &= ~Uint32(SDL_BUTTON(which));
        push(e);
    }

    void key(const std::string& name, bool down) {
        SDL_Event e = make(down ? SDL_KEYDOWN : SDL_KEYUP);
        e.key.windowID = windowId;
        e.key.state = down ? SDL_PRESSED : SDL_RELEASED;
        e.key.keysym.sym = SDL_GetKeyFromName(name.c_str());
        e.key.keysym.scancode = SDL_GetScancodeFromKey(e.key.keysym.sym);
        e.key.keysym.mod = mod;
        push(e);
    }

    void drop(Uint32 type, const char* file) {
        SDL_Event e = make(type);
        e.drop.windowID = windowId;
        e.drop.file = file ? SDL_strdup(file) : nullptr;
        push(e);
    }
};

// The buttons of a script event, in SDL's numbers, left to right.
std::vector<Uint8> sdlButtons(const MouseButtons& b) {
    std::vector<Uint8> out;
    if (b.left) out.push_back(SDL_BUTTON_LEFT);
    if (b.middle) out.push_back(SDL_BUTTON_MIDDLE);
    if (b.right) out.push_back(SDL_BUTTON_RIGHT);
    return out;
}

} // namespace

ScriptStep feedScript(ScriptPlayer& player, SDL_Window* window) {
    if (player.next >= player.script.events.size()) return ScriptStep::Done;
    const ScriptEvent& event = player.script.events[player.next];
    if (isBarrier(event.kind)) return ScriptStep::Barrier;
    ++player.next;
    if (event.shift || player.shiftSet) {
        SDL_SetModState(event.shift ? KMOD_LSHIFT : KMOD_NONE);
        player.shiftSet = event.shift;
    }
    Pusher p{player, SDL_GetWindowID(window), Uint16(event.shift ? KMOD_LSHIFT : KMOD_NONE)};
    const std::vector<Uint8> buttons = sdlButtons(event.buttons);
    switch (event.kind) {
    case Kind::Move:
        p.move(*event.at);
        break;
    case Kind::Press:
    case Kind::Release:
        p.moveIfElsewhere(event.at);
        p.button(buttons.front(), event.kind == Kind::Press, 1);
        break;
    case Kind::Click:
    case Kind::DoubleClick:
        p.moveIfElsewhere(event.at);
        p.button(buttons.front(), true, 1);
        p.button(buttons.front(), false, 1);
        if (event.kind == Kind::DoubleClick) {
            p.button(buttons.front(), true, 2);
            p.button(buttons.front(), false, 2);
        }
        break;
    case Kind::Drag: {
        p.moveIfElsewhere(event.at);
        for (Uint8 b : buttons) p.button(b, true, 1);
        const glm::ivec2 from = *event.at;
        for (int k = 1; k <= event.steps; ++k) {
            const double t = double(k) / double(event.steps);
            p.move(glm::ivec2(from.x + int(std::lround(t * double(event.to.x - from.x))),
                              from.y + int(std::lround(t * double(event.to.y - from.y)))));
        }
        for (auto b = buttons.rbegin(); b != buttons.rend(); ++b) p.button(*b, false, 1);
        break;
    }
    case Kind::Wheel: {
        p.moveIfElsewhere(event.at);
        SDL_Event e = p.make(SDL_MOUSEWHEEL);
        e.wheel.windowID = SDL_GetWindowID(window);
        e.wheel.y = Sint32(event.notches); // toward 0, as SDL's integer notches
        e.wheel.preciseY = event.notches;
        e.wheel.direction = SDL_MOUSEWHEEL_NORMAL;
        e.wheel.mouseX = player.cursor.x;
        e.wheel.mouseY = player.cursor.y;
        p.push(e);
        break;
    }
    case Kind::Key:
        p.key(event.text, true);
        p.key(event.text, false);
        break;
    case Kind::Drop:
        p.drop(SDL_DROPBEGIN, nullptr);
        p.drop(SDL_DROPFILE, event.text.c_str());
        p.drop(SDL_DROPCOMPLETE, nullptr);
        break;
    case Kind::Resize:
        SDL_SetWindowSize(window, event.at->x, event.at->y);
        break;
    case Kind::Quit: {
        SDL_Event e = p.make(SDL_QUIT);
        p.push(e);
        break;
    }
    case Kind::Wait:
    case Kind::Screenshot:
    case Kind::WindowScreenshot:
        break;
    }
    return ScriptStep::Pushed;
}

const ScriptEvent* scriptBarrier(const ScriptPlayer& player) {
    if (player.next >= player.script.events.size()) return nullptr;
    const ScriptEvent& event = player.script.events[player.next];
    return isBarrier(event.kind) ? &event : nullptr;
}

void passBarrier(ScriptPlayer& player) {
    if (scriptBarrier(player)) ++player.next;
}

} // namespace facet
