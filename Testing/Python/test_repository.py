"""The house rules that a reader of the tree relies on, checked on the tree itself:

- the layering of the VTK-free core is real: each folder under Filters/Base is one library
  (polycube_add_base_library in its CMakeLists.txt), every source of the folder is in it, and every
  #include of a folder's code names its own folder or one its library depends on (directly or through
  others); nothing under Filters/Base includes VTK;
- a folder holds at most 8 sources and a source file at most 700 lines;
- commit subjects after the one that set the rule are at most 72 characters.
"""
import os
import re
import subprocess
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BASE = os.path.join(ROOT, "Filters", "Base")
MAX_SOURCES_PER_FOLDER = 8
MAX_LINES_PER_SOURCE = 700
MAX_SUBJECT = 72
# The last commit before the subject rule (issue 27); its subjects and those before it are history.
SUBJECT_RULE_BASE = "cec4175"

def read(path):
    with open(path) as f:
        return f.read()


INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
LIBRARY = re.compile(r"polycube_add_base_library\((\w+)(.*?)\)", re.S)


def base_libraries():
    """{folder (relative to Filters/Base): (library name, [sources], [PolycubeBase:: dependencies])}."""
    libraries = {}
    for folder, _, files in os.walk(BASE):
        if "CMakeLists.txt" not in files or folder == BASE:
            continue
        text = read(os.path.join(folder, "CMakeLists.txt"))
        match = LIBRARY.search(text)
        if match is None:
            continue
        words = match.group(2).split()
        sections, key = {"SOURCES": [], "DEPENDS": [], "PRIVATE_DEPENDS": []}, None
        for word in words:
            if word in sections:
                key = word
            elif key is not None:
                sections[key].append(word)
        deps = [d.split("::", 1)[1] for d in sections["DEPENDS"] if d.startswith("PolycubeBase::")]
        libraries[os.path.relpath(folder, BASE)] = (match.group(1), sections["SOURCES"], deps)
    return libraries


def closure(libraries):
    """{library: every library it reaches through DEPENDS}."""
    direct = {name: set(deps) for name, _, deps in libraries.values()}
    reach = {}

    def visit(name, path=()):
        if name in path:
            raise AssertionError("dependency cycle: %s" % " -> ".join(path + (name,)))
        if name not in reach:
            found = set()
            for dep in direct.get(name, ()):
                found |= {dep} | visit(dep, path + (name,))
            reach[name] = found
        return reach[name]

    for name in direct:
        visit(name)
    return reach


class Layering(unittest.TestCase):
    def setUp(self):
        self.libraries = base_libraries()
        self.folder_of_library = {lib: folder for folder, (lib, _, _) in self.libraries.items()}

    def folder_of_include(self, include):
        """The library folder a quoted include lives in: the longest folder prefix of its path."""
        candidates = [f for f in self.libraries if include.startswith(f + "/")]
        return max(candidates, key=len) if candidates else None

    def test_every_folder_with_code_is_a_library_of_all_its_sources(self):
        for folder, _, files in os.walk(BASE):
            sources = sorted(f for f in files if f.endswith(".cpp"))
            if not sources:
                continue
            rel = os.path.relpath(folder, BASE)
            self.assertIn(rel, self.libraries, "Filters/Base/%s has sources but no polycube_add_base_library" % rel)
            self.assertEqual(sorted(self.libraries[rel][1]), sources, "the library of Filters/Base/%s" % rel)

    def test_includes_follow_the_declared_dependencies(self):
        reach = closure(self.libraries)
        self.assertIn("Common", self.folder_of_library)
        checked = 0
        for folder, (lib, _, _) in sorted(self.libraries.items()):
            allowed = {folder} | {self.folder_of_library[d] for d in reach[lib]}
            path = os.path.join(BASE, folder)
            for name in sorted(os.listdir(path)):
                if not name.endswith((".h", ".cpp")):
                    continue
                text = read(os.path.join(path, name))
                self.assertNotRegex(text, r'#\s*include\s*[<"]vtk', "Filters/Base/%s/%s includes VTK" % (folder, name))
                for include in INCLUDE.findall(text):
                    target = self.folder_of_include(include)
                    self.assertIsNotNone(target, "Filters/Base/%s/%s includes %s, in no library folder" % (
                        folder, name, include))
                    self.assertIn(target, allowed, "Filters/Base/%s/%s includes %s: library %s does not depend on "
                                  "%s (its CMakeLists.txt DEPENDS)" % (folder, name, include, lib, target))
                    checked += 1
        self.assertGreater(checked, 100)

    def test_the_solver_command_links_the_solver_alone(self):
        text = read(os.path.join(ROOT, "Filters", "Tools", "CMakeLists.txt"))
        link = re.search(r"target_link_libraries\(polycube-solve([^)]*)\)", text).group(1).split()
        self.assertEqual(sorted(l for l in link if l.startswith("PolycubeBase")),
                         ["PolycubeBase::SolverFormat", "PolycubeBase::SolverSearch"])


class Sizes(unittest.TestCase):
    def test_core_folders_hold_at_most_eight_sources(self):
        for folder, _, files in os.walk(BASE):
            sources = [f for f in files if f.endswith(".cpp")]
            self.assertLessEqual(len(sources), MAX_SOURCES_PER_FOLDER, "%s: %d sources" % (
                os.path.relpath(folder, ROOT), len(sources)))

    def test_source_files_hold_at_most_700_lines(self):
        for top in ("Filters", "Plugin"):
            for folder, _, files in os.walk(os.path.join(ROOT, top)):
                for name in files:
                    if name.endswith((".h", ".cpp", ".cxx", ".py")):
                        with open(os.path.join(folder, name)) as f:
                            lines = sum(1 for _ in f)
                        self.assertLessEqual(lines, MAX_LINES_PER_SOURCE, "%s: %d lines" % (
                            os.path.relpath(os.path.join(folder, name), ROOT), lines))


class CommitSubjects(unittest.TestCase):
    def test_subjects_after_the_rule_are_short(self):
        git = ["git", "-C", ROOT]
        known = subprocess.run(git + ["cat-file", "-e", SUBJECT_RULE_BASE + "^{commit}"], capture_output=True)
        self.assertEqual(known.returncode, 0, "the source tree is not a git clone with commit %s" % SUBJECT_RULE_BASE)
        subjects = subprocess.run(git + ["log", "--format=%h %s", SUBJECT_RULE_BASE + "..HEAD"], check=True,
                                  capture_output=True, text=True).stdout.splitlines()
        for line in subjects:
            commit, subject = line.split(" ", 1)
            self.assertLessEqual(len(subject), MAX_SUBJECT, "commit %s: subject of %d characters: %s" % (
                commit, len(subject), subject))


if __name__ == "__main__":
    unittest.main()
