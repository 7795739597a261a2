#!/usr/bin/python3
"""The include check: the folders of xefg form a layered order, and no #include runs against it.

Reads the `#include "..."` lines of framework/, the wings (meshfree/, enrichment/, adaptivity/)
and apps/ (cli/ on top), and reports, with file:line,
  - every include that runs upward between tiers: framework < meshfree, enrichment,
    adaptivity < apps < cli (framework includes no wing, a wing no app);
  - every cycle among the folders of framework/ (framework/core, framework/mesh, ...): a folder
    loop such as mesh -> io -> field -> approx -> mesh, found as the strongly connected
    components (Tarjan) of the folder graph, each shown as its shortest cycle with an include
    per step. (A wing's root holds its registration, which includes the wing's folders and is
    included by their registering files: the wings' folders are not checked for loops.)
A folder is the first two path components (framework/io); files directly in a tier's root
(enrichment/enriched.hpp) are the folder of the tier's root. Exits 1 on a finding, 0 otherwise.
Usage: check_includes.py [--order] [SOURCE_DIR]  (default: the checkout this script lies in);
--order also prints the folders of framework/ by level (each above every folder it includes).
"""
import os
import re
import sys

TIERS = {"framework": 0, "meshfree": 1, "enrichment": 1, "adaptivity": 1, "apps": 2, "cli": 3}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
SUFFIXES = (".hpp", ".cpp", ".h", ".cc", ".inl")


def folder_of(path):
    """framework/io/scene.cpp -> framework/io; enrichment/enriched.hpp -> enrichment."""
    parts = path.split("/")
    return "/".join(parts[:2]) if len(parts) > 2 else parts[0]


def scan(root):
    """The includes of the tiers' sources: (from_path, line, to_path) with repository paths."""
    edges = []
    for tier in TIERS:
        for base, dirs, files in os.walk(os.path.join(root, tier)):
            dirs.sort()
            for name in sorted(files):
                if not name.endswith(SUFFIXES):
                    continue
                path = os.path.relpath(os.path.join(base, name), root)
                with open(os.path.join(root, path), encoding="utf-8", errors="replace") as f:
                    for number, text in enumerate(f, 1):
                        m = INCLUDE.match(text)
                        if m and m.group(1).split("/")[0] in TIERS:
                            edges.append((path, number, m.group(1)))
    return edges


def upward(edges):
    """Includes from a lower tier into a higher one."""
    found = []
    for path, line, target in edges:
        low, high = path.split("/")[0], target.split("/")[0]
        if TIERS[high] > TIERS[low]:
            found.append(f"{path}:{line}: includes {target}: {low} (tier {TIERS[low]}) may not include "
                         f"{high} (tier {TIERS[high]})")
    return found


def strongly_connected(graph):
    """Tarjan's strongly connected components (Tarjan 1972), iterative."""
    index, low, on_stack, stack, components, counter = {}, {}, set(), [], [], [0]
    for start in sorted(graph):
        if start in index:
            continue
        work = [(start, iter(sorted(graph[start])))]
        index[start] = low[start] = counter[0]
        counter[0] += 1
        stack.append(start)
        on_stack.add(start)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is not None:
                if child not in index:
                    index[child] = low[child] = counter[0]
                    counter[0] += 1
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(sorted(graph.get(child, ())))))
                elif child in on_stack:
                    low[node] = min(low[node], index[child])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                component = []
                while True:
                    member = stack.pop()
                    on_stack.discard(member)
                    component.append(member)
                    if member == node:
                        break
                if len(component) > 1:
                    components.append(sorted(component))
    return components


def shortest_cycle(graph, start, members):
    """The shortest folder path start -> ... -> start inside members (breadth first)."""
    parent, queue = {}, [start]
    while queue:
        node = queue.pop(0)
        for child in sorted(graph.get(node, ())):
            if child not in members:
                continue
            if child == start:
                path = [node]
                while path[-1] != start:
                    path.append(parent[path[-1]])
                return list(reversed(path)) + [start]
            if child not in parent:
                parent[child] = node
                queue.append(child)
    return [start]


def cycles(edges):
    """Each folder loop inside framework/: its shortest cycle, with the includes along it."""
    graph, where = {}, {}
    for path, line, target in edges:
        a, b = folder_of(path), folder_of(target)
        if not (a.startswith("framework/") and b.startswith("framework/")):
            continue
        graph.setdefault(b, set())
        if a != b:
            graph.setdefault(a, set()).add(b)
            where.setdefault((a, b), []).append(f"{path}:{line}: includes {target}")
    found = []
    for component in strongly_connected(graph):
        loop = shortest_cycle(graph, component[0], set(component))
        lines = [f"folder loop {' -> '.join(f.split('/', 1)[1] for f in loop)}"
                 f" (strongly connected: {', '.join(component)}):"]
        for a, b in zip(loop, loop[1:]):
            sites = where[(a, b)]
            more = f" (and {len(sites) - 1} more)" if len(sites) > 1 else ""
            lines.append(f"  {sites[0]}{more}")
        found.append("\n".join(lines))
    return found


def layers(edges):
    """The folders of framework/ by level: a folder's level is one above the highest it includes."""
    graph = {}
    for path, _, target in edges:
        a, b = folder_of(path), folder_of(target)
        if a.startswith("framework/") and b.startswith("framework/"):
            graph.setdefault(a, set())
            graph.setdefault(b, set())
            if a != b:
                graph[a].add(b)
    level = {}

    def level_of(node, seen=()):
        if node not in level:
            below = [level_of(b, seen + (node,)) for b in graph[node] if b not in seen]
            level[node] = 1 + max(below, default=-1)
        return level[node]

    by_level = {}
    for node in graph:
        by_level.setdefault(level_of(node), []).append(node.split("/", 1)[1])
    return " < ".join(", ".join(sorted(by_level[k])) for k in sorted(by_level))


def main():
    args = [a for a in sys.argv[1:] if a != "--order"]
    root = args[0] if args else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    edges = scan(root)
    if "--order" in sys.argv[1:]:
        print(layers(edges))
    if not edges:
        print(f"check_includes: no includes found under {root}", file=sys.stderr)
        return 1
    findings = upward(edges) + cycles(edges)
    for finding in findings:
        print(finding)
    folders = {folder_of(p) for p, _, _ in edges}
    print(f"check_includes: {len(edges)} includes in {len(folders)} folders, {len(findings)} findings")
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
