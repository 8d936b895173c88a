"""Give every C++ file of the plugin LAMMPS's file header, with the contributing author.

    python tools/add_headers.py "Full Name (Affiliation)" [--check]

LAMMPS source files open with a block naming the package and its license, followed by a
"Contributing author" block (see any file of a package in lammps/src). This script puts
that pair of blocks at the top of each .cpp and .h file of src/SPH-EXLO, replacing the
package's present one-block header, and leaves the rest of each file unchanged. With
--check it only lists the files whose header differs, and exits with status 1 if any
does. Run it once the author's name is decided; it touches the top of the files only.
"""

import argparse
import glob
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RULE = "-" * 73

HEADER = f"""/* {RULE[:-3]}
   SPH-EXLO: solid-mechanics SPH for extreme deformation, a LAMMPS plugin package.
   This software is distributed under the GNU General Public License.

   See the README file in the top-level SPH-EXLO directory.
{RULE} */

/* {RULE[:-3]}
   Contributing author: {{author}}
{RULE} */
"""

OLD = re.compile(r"\A(/\* -{10,}\n.*?-{10,} \*/\n)(\n/\* -{10,}\n   Contributing author.*?-{10,} \*/\n)?",
                 re.S)


def expected(text, author):
    header = HEADER.format(author=author)
    match = OLD.match(text)
    body = text[match.end():] if match else "\n" + text
    return header + body


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("author")
    parser.add_argument("--check", action="store_true")
    args = parser.parse_args(argv)
    differ = []
    for path in sorted(glob.glob(os.path.join(ROOT, "src", "SPH-EXLO", "*.[ch]*"))):
        text = open(path).read()
        new = expected(text, args.author)
        if new != text:
            differ.append(os.path.relpath(path, ROOT))
            if not args.check:
                open(path, "w").write(new)
    verb = "differ" if args.check else "updated"
    print(f"add_headers: {len(differ)} files {verb}" + ("".join(f"\n  {p}" for p in differ) if args.check else ""))
    return 1 if args.check and differ else 0


if __name__ == "__main__":
    sys.exit(main())
