"""The system Chromium, headless, driven by playwright: how the project's pages are checked.

`chromium()` opens Debian's /usr/bin/chromium (never playwright's own browser download) with
a new empty profile, WebGL2 on SwiftShader (DESIGN §7); `open_page()` opens a local file and
records console errors, uncaught exceptions and every request that leaves the file (refused:
the pages must be self-contained). The viewer's and the report's browser tests and the three.js
check (`report.threejs`) share them. playwright is the `test` extra, imported only here.
"""

from __future__ import annotations

import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

from playwright.sync_api import BrowserContext, Page, Request, Route, sync_playwright

CHROMIUM = "/usr/bin/chromium"
# DESIGN §7 (WebGL2 through SwiftShader), plus what root and a closed network need: no
# sandbox, and none of Chromium's background connections.
FLAGS = ("--headless=new", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--no-sandbox",
         "--disable-quic", "--no-first-run", "--disable-background-networking",
         "--disable-component-update", "--disable-sync")


@contextmanager
def chromium() -> Iterator[BrowserContext]:
    """The system Chromium, headless, with a new empty profile."""
    with (tempfile.TemporaryDirectory(prefix="bandlimit-chromium-") as profile,
          sync_playwright() as pw):
        context = pw.chromium.launch_persistent_context(
            profile, executable_path=CHROMIUM, headless=True, args=list(FLAGS),
            viewport={"width": 1600, "height": 1000})
        try:
            yield context
        finally:
            context.close()


@dataclass
class OpenPage:
    page: Page
    console_errors: list[str] = field(default_factory=list)
    page_errors: list[str] = field(default_factory=list)
    outside: list[str] = field(default_factory=list)  # requests for anything but the file itself

    def problems(self) -> list[str]:
        return self.console_errors + self.page_errors + [f"request {u}" for u in self.outside]


def open_page(context: BrowserContext, path: Path) -> OpenPage:
    """Open a local file; record console errors, uncaught exceptions and every request that
    leaves the file (refused: the pages must be self-contained)."""
    page = context.new_page()
    opened = OpenPage(page)
    url = path.resolve().as_uri()

    def route(r: Route, request: Request) -> None:
        if request.url == url or request.url.startswith("data:"):
            r.continue_()
        else:
            opened.outside.append(request.url)
            r.abort()
    page.route("**/*", route)
    page.on("console",
            lambda m: opened.console_errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: opened.page_errors.append(str(e)))
    page.goto(url)
    return opened
