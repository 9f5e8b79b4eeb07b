"""`phugoid explore`: the interactive explorer, a local web page with sliders (docs/explore.md).

Needs the ``explore`` extra (Bokeh); it is imported only here, when the command runs.
"""
from __future__ import annotations

NAME = "explore"
HELP = "interactive explorer in the browser: sliders for derivatives, mass, c.g., airspeed; live poles and Levels"
DESCRIPTION = ("Serve a local web page (Bokeh) on which every derivative, the mass, the inertias, the c.g., the "
               "airspeed and the altitude of one flight condition are sliders; every move updates the pole maps "
               "(the file's poles as ghosts and the path the poles travelled), the mode table with MIL-F-8785C "
               "Levels and margins, the eigenvalue sensitivities of one mode and a linear time response. The page "
               "saves the modified aircraft as a new TOML file and gives a shareable link with the slider state. "
               "It binds to 127.0.0.1 unless --host says otherwise and needs no network. Needs the explore extra: "
               "pip install 'phugoid[explore]'. Stop it with Ctrl-C.")


def add_arguments(p):
    p.add_argument("aircraft", metavar="AIRCRAFT",
                   help="built-in aircraft name (see `phugoid list`) or path to a phugoid .toml file")
    p.add_argument("--condition", "-c", metavar="NAME",
                   help="flight condition opened first (default: the only one, or the first)")
    p.add_argument("--port", type=int, default=8050, metavar="PORT",
                   help="TCP port of the page (default 8050; 0: a free one)")
    p.add_argument("--host", default="127.0.0.1", metavar="ADDRESS",
                   help="address to listen on (default 127.0.0.1: this machine only)")
    p.add_argument("--no-browser", action="store_true", help="only serve the page; do not open a browser")


def run(args) -> int:
    import sys
    import webbrowser

    from phugoid.errors import DataError, PhugoidError
    from phugoid.io.aircraft_toml import load_aircraft

    if not 0 <= args.port <= 65535:
        raise DataError(f"--port must be between 0 and 65535, got {args.port}")
    if str(args.aircraft).lower().endswith(".avl") or str(args.aircraft).startswith("jsbsim:"):
        raise DataError(f"'{args.aircraft}': explore opens phugoid aircraft files (.toml) and built-in names; "
                        f"convert it first with `phugoid import`")
    ac = load_aircraft(args.aircraft)
    cond = ac.condition(args.condition) if (args.condition or len(ac.conditions) == 1) else ac.conditions[0]
    try:
        from phugoid.explore.server import LOOPBACK, make_server
    except ImportError as exc:
        if "bokeh" not in str(exc).lower() and "tornado" not in str(exc).lower():
            raise
        raise PhugoidError("phugoid explore needs Bokeh: install phugoid[explore] "
                           "(pip install 'phugoid[explore]')") from None
    server = make_server(args.aircraft, cond.name, host=args.host, port=args.port)
    server.start()
    shown = f"[{args.host}]" if ":" in args.host else args.host
    url = f"http://{shown}:{server.port}/"
    where = ("this machine only" if args.host in LOOPBACK
             else "reachable from other machines: anyone who reaches it can read aircraft files and save new ones")
    print(f"phugoid explore: {ac.name} condition {cond.name} at {url} (bound to {args.host}, {where}); "
          f"Ctrl-C stops it", flush=True)
    if not args.no_browser:
        try:
            webbrowser.open(url)
        except webbrowser.Error as exc:  # no browser: the page is still served
            print(f"phugoid: note: could not open a browser ({exc}); open {url}", file=sys.stderr)
    try:
        server.io_loop.start()
    except KeyboardInterrupt:
        pass
    finally:
        server.stop()
    print("phugoid explore: stopped", flush=True)
    return 0
