// The chapter's panel in HTML, made from its parameters: the same names, kinds, ranges,
// defaults and meanings as `--list-params` prints (common/core/params_json.hpp gives them as
// JSON). The browser has no Dear ImGui (Debian ships none to build for it), so this is the
// panel there: one section a group ("light", "waves", ...), one control a parameter, its
// meaning as its tooltip. Every change goes to the chapter as `--set` would take it, and into
// the page's address, so that the address always opens the chapter as it is now.
//
//   WaterPanel.build(container, params, chapter, options)
//     params:  the parsed JSON list;
//     chapter: { set(name, text) -> "" or an error, view(name), pause(paused), time(seconds) };
//              view, pause and time may be missing (their controls are left out);
//     options: { views: ["above", ...], onError(message) }.
"use strict";

const WaterPanel = (() => {
    // A number as --set takes it: at most 6 significant digits, no exponent for usual values.
    function numberText(value) {
        return String(Number(value.toPrecision(6)));
    }

    // Colours are given 0..1 a channel; the picker speaks #rrggbb.
    function colorToHex(rgb) {
        return "#" + rgb.map((c) => Math.round(Math.min(Math.max(c, 0), 1) * 255)
                                       .toString(16).padStart(2, "0")).join("");
    }
    function hexToColor(hex) {
        return [1, 3, 5].map((i) => parseInt(hex.substr(i, 2), 16) / 255);
    }

    // The value of a parameter as --set takes it.
    function valueText(param, value) {
        switch (param.type) {
        case "bool":
            return value ? "on" : "off";
        case "color":
            return value.map(numberText).join(",");
        case "choice":
            return value;
        case "int":
            return String(Math.round(value));
        default:
            return numberText(value);
        }
    }

    function sameValue(a, b) {
        return JSON.stringify(a) === JSON.stringify(b);
    }

    // The address's query with every changed parameter as set=name=value, and the other keys
    // (view, time, size, ...) kept as they were.
    function addressWith(changed, search) {
        const query = new URLSearchParams(search);
        query.delete("set");
        for (const [name, text] of changed) {
            query.append("set", name + "=" + text);
        }
        const text = query.toString();
        return text === "" ? "" : "?" + text;
    }

    // One control for one parameter; `changed(value)` is called with the new value.
    function control(param, changed) {
        const row = document.createElement("label");
        row.className = "water-param";
        row.title = param.meaning;
        const name = document.createElement("span");
        name.className = "water-param-name";
        name.textContent = param.name.includes(".") ? param.name.split(".").slice(1).join(".")
                                                     : param.name;
        row.appendChild(name);
        let input;
        const shown = document.createElement("output");
        switch (param.type) {
        case "bool":
            input = document.createElement("input");
            input.type = "checkbox";
            input.checked = param.value;
            input.addEventListener("change", () => changed(input.checked));
            break;
        case "color":
            input = document.createElement("input");
            input.type = "color";
            input.value = colorToHex(param.value);
            input.addEventListener("input", () => changed(hexToColor(input.value)));
            break;
        case "choice":
            input = document.createElement("select");
            for (const choice of param.choices) {
                const option = document.createElement("option");
                option.value = option.textContent = choice;
                input.appendChild(option);
            }
            input.value = param.value;
            input.addEventListener("change", () => changed(input.value));
            break;
        default:
            input = document.createElement("input");
            input.type = "range";
            if (param.powerOfTwo) {
                // The slider moves over the exponents: every stop is a power of two.
                input.dataset.powerOfTwo = "1";
                input.min = Math.log2(param.min);
                input.max = Math.log2(param.max);
                input.step = 1;
                input.value = Math.log2(param.value);
                shown.textContent = String(param.value);
                input.addEventListener("change", () => {
                    const value = 2 ** Number(input.value);
                    shown.textContent = String(value);
                    changed(value);
                });
            } else {
                input.min = param.min;
                input.max = param.max;
                input.step = param.type === "int" ? 1 : (param.max - param.min) / 1000;
                input.value = param.value;
                shown.textContent = valueText(param, param.value);
                input.addEventListener("input", () => {
                    const value = Number(input.value);
                    shown.textContent = valueText(param, value);
                    changed(value);
                });
            }
        }
        input.className = "water-param-input";
        input.dataset.param = param.name;
        row.appendChild(input);
        if (shown.textContent !== "") {
            row.appendChild(shown);
        }
        return row;
    }

    function build(container, params, chapter, options = {}) {
        const onError = options.onError || ((message) => console.error(message));
        const changed = new Map();  // name -> text, the parameters away from their defaults
        for (const param of params) {
            if (!sameValue(param.value, param.default)) {
                changed.set(param.name, valueText(param, param.value));
            }
        }
        const panel = document.createElement("form");
        panel.className = "water-panel";
        panel.addEventListener("submit", (event) => event.preventDefault());

        if (options.views && options.views.length > 0 && chapter.view) {
            const views = {name: "view", type: "choice", choices: options.views,
                           value: new URLSearchParams(window.location.search).get("view") ||
                                      options.views[0],
                           meaning: "where the camera stands (the chapter's views)"};
            panel.appendChild(control(views, (value) => {
                chapter.view(value);
                const query = new URLSearchParams(window.location.search);
                query.set("view", value);
                window.history.replaceState(null, "", "?" + query.toString());
            }));
        }
        if (chapter.pause) {
            const pause = {name: "paused", type: "bool", value: false,
                           meaning: "stop the chapter's clock"};
            panel.appendChild(control(pause, (value) => chapter.pause(value)));
        }
        if (chapter.time) {
            const start = Number(new URLSearchParams(window.location.search).get("time")) || 0;
            const time = {name: "time", type: "float", value: Math.min(start, 60), min: 0, max: 60,
                          meaning: "the chapter's clock, in seconds (moves it there)"};
            panel.appendChild(control(time, (value) => chapter.time(value)));
        }

        let group = null;
        for (const param of params) {
            if (group === null || group.dataset.group !== param.group) {
                group = document.createElement("fieldset");
                group.dataset.group = param.group;
                const legend = document.createElement("legend");
                legend.textContent = param.group;
                group.appendChild(legend);
                panel.appendChild(group);
            }
            group.appendChild(control(param, (value) => {
                const text = valueText(param, value);
                const error = chapter.set(param.name, text);
                if (error) {
                    onError(error);
                    return;
                }
                if (sameValue(value, param.default)) {
                    changed.delete(param.name);
                } else {
                    changed.set(param.name, text);
                }
                window.history.replaceState(null, "",
                                            addressWith(changed, window.location.search) ||
                                                window.location.pathname);
            }));
        }
        container.appendChild(panel);
        return panel;
    }

    // Moves the control of `name` to `text` (as --set would take it) and fires the event a hand
    // would: what the browser tests do to the live panel. False if there is no such control.
    function move(container, name, text) {
        const input = container.querySelector(`[data-param="${name}"]`);
        if (input === null) {
            return false;
        }
        if (input.type === "checkbox") {
            input.checked = ["on", "true", "1"].includes(text);
            input.dispatchEvent(new Event("change"));
        } else if (input.type === "color") {
            input.value = colorToHex(text.split(",").map(Number));
            input.dispatchEvent(new Event("input"));
        } else if (input.tagName === "SELECT") {
            input.value = text;
            input.dispatchEvent(new Event("change"));
        } else if (input.dataset.powerOfTwo) {
            input.value = Math.log2(Number(text));  // a power of two's slider is its exponent
            input.dispatchEvent(new Event("change"));
        } else {
            input.value = text;
            input.dispatchEvent(new Event("input"));
        }
        return true;
    }

    return {build, move, valueText, addressWith, colorToHex, hexToColor};
})();
