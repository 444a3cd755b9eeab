"""What every study script ends with: its Markdown table on stdout and, with --out, in a file."""


def emit(lines, out=None):
    text = "\n".join(lines)
    print(text)
    if out:
        with open(out, "w") as f:
            f.write(text + "\n")
