# A GitHub Actions workflow that comments on a pull request with one picture per commit that
# changed a model: before | after, the changed parts in their operation's colour. The pictures
# come from `git meshlog --png` (a software rasterizer: no GPU, no browser), the whole history
# as an HTML page from `git meshlog --html`, attached as an artifact.
#
# Copy to .github/workflows/model-pictures.yml and set MODEL and MESHLOG_REPO. Comments cannot carry images
# inline, so the PNGs are pushed to a branch of their own (meshlog-pictures, one folder per pull
# request) and the comment links them from there.
name: model pictures
on: pull_request
permissions:
  contents: write        # the meshlog-pictures branch
  pull-requests: write   # the comment
jobs:
  pictures:
    runs-on: ubuntu-latest
    env:
      MODEL: model.stl
      MESHLOG_REPO: ""   # the URL you clone git-meshlog from
    steps:
      - uses: actions/checkout@v4
        with:
          fetch-depth: 0   # the model's history
      - name: Build git-meshlog
        run: |
          git clone --depth 1 "$MESHLOG_REPO" "$RUNNER_TEMP/git-meshlog"
          sudo "$RUNNER_TEMP/git-meshlog/scripts/install-deps.sh"
          "$RUNNER_TEMP/git-meshlog/scripts/build.sh" --target git-meshlog
          echo "$RUNNER_TEMP/git-meshlog/build" >> "$GITHUB_PATH"
      - name: Draw the steps of this pull request
        run: |
          # -n: the commits of the pull request, and the version before them as the first
          # step's base.
          n=$(git rev-list --count "origin/$GITHUB_BASE_REF..HEAD" -- "$MODEL")
          mkdir -p pictures
          git meshlog -q -n "$n" --png=pictures --html=pictures/history.html -- "$MODEL"
          git meshlog -q -n "$n" --oneline --no-color -- "$MODEL" > pictures/log.txt
      - uses: actions/upload-artifact@v4
        with:
          name: model-history
          path: pictures
      - name: Comment with the pictures
        env:
          GH_TOKEN: ${{ github.token }}
          PR: ${{ github.event.pull_request.number }}
        run: |
          dir="pr-$PR"
          git fetch origin meshlog-pictures || true
          git worktree add -B meshlog-pictures "$RUNNER_TEMP/pics" origin/meshlog-pictures 2>/dev/null ||
            { git worktree add --detach "$RUNNER_TEMP/pics" && git -C "$RUNNER_TEMP/pics" switch --orphan meshlog-pictures; }
          rm -rf "$RUNNER_TEMP/pics/$dir" && mkdir -p "$RUNNER_TEMP/pics/$dir"
          cp pictures/*.png "$RUNNER_TEMP/pics/$dir/"
          git -C "$RUNNER_TEMP/pics" add -A "$dir"
          git -C "$RUNNER_TEMP/pics" -c user.name=ci -c user.email=ci@localhost commit -qm "pictures of #$PR" || true
          git -C "$RUNNER_TEMP/pics" push -q origin meshlog-pictures
          raw="https://raw.githubusercontent.com/$GITHUB_REPOSITORY/meshlog-pictures/$dir"
          {
            echo "### $MODEL, part by part"
            echo '```'; cat pictures/log.txt; echo '```'
            for f in pictures/*.png; do echo "![$(basename "$f" .png)]($raw/$(basename "$f"))"; done
            echo "The whole history with a 3D view: the **model-history** artifact of this run (history.html)."
          } > comment.md
          gh pr comment "$PR" --body-file comment.md
