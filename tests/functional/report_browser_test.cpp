// The report in a real browser (Debian's chromium, headless; registered only when CMake found it):
// the page of a run directory (report_run_dir.hpp: calibration and evaluation) is loaded from disk
// (file://, no network), screenshotted, and every <img> checked to have loaded: a copy of the page
// with a small script that, on the load event, writes "loaded/total" and the failed sources into
// the body's attributes, read back with --dump-dom in the same browser run as the screenshot. One
// deliberately missing image in the copy proves the check sees a failure.
#include <catch2/catch.hpp>

#include <filesystem>
#include <regex>
#include <string>

#include "cli_run.hpp"
#include "report_run_dir.hpp"

namespace {

// chromium as root needs --no-sandbox; its own profile in the test's folder.
std::string chromium(const cli::TempDir& dir) {
  return std::string("'") + IMUCAL_CHROMIUM +
         "' --headless=new --no-sandbox --disable-gpu --no-first-run --no-default-browser-check "
         "--disable-extensions --disable-background-networking --disable-component-update --hide-scrollbars "
         "--user-data-dir='" +
         (dir / "profile") + "'";
}

}  // namespace

TEST_CASE("the report loads in chromium with every image", "[report][browser]") {
  cli::TempDir dir;
  const std::string run = report_test::make_run_dir(dir, false);
  const std::string out = dir / "rep";
  const cli::Result r = cli::run("report -i '" + run + "' -o '" + out + "'", dir);
  INFO(r.err);
  REQUIRE(r.status == 0);
  std::string html = cli::slurp(out + "/index.html");
  int images = 0;
  const std::regex img("<img ");
  for (std::sregex_iterator it(html.begin(), html.end(), img), end; it != end; ++it) ++images;
  REQUIRE(images >= 5);  // calibration residuals, accel and gyro against and minus reference

  // The copy with the check, and one image that cannot load.
  const std::string script =
      "<img src=\"no-such-image.png\" alt=\"control\"><script>window.addEventListener('load', function () {"
      "var ok = 0, bad = []; for (var i = 0; i < document.images.length; i++) { var m = document.images[i];"
      "if (m.complete && m.naturalWidth > 0) ok++; else bad.push(m.getAttribute('src')); }"
      "document.body.setAttribute('data-images', ok + '/' + document.images.length);"
      "document.body.setAttribute('data-broken', bad.join(' ')); });</script></body>";
  html.replace(html.rfind("</body>"), 7, script);
  cli::write_text(out + "/check.html", html);
  // One browser start for both (about 8 s each here): the DOM after the load event, and a
  // screenshot of the same page (the report plus the control image).
  const std::string dom = dir / "dom.html";
  const std::string png = dir / "page.png";
  const std::string cmd =
      chromium(dir) + " --window-size=1280,2000 --virtual-time-budget=10000 --dump-dom --screenshot='" + png +
      "' 'file://" + out + "/check.html' >'" + dom + "' 2>'" + (dir / "chromium.err") + "'";
  REQUIRE(std::system(cmd.c_str()) == 0);
  const std::string body = cli::slurp(dom);
  INFO(cli::slurp(dir / "chromium.err"));
  CHECK(body.find("data-images=\"" + std::to_string(images) + "/" + std::to_string(images + 1) + "\"") !=
        std::string::npos);
  CHECK(body.find("data-broken=\"no-such-image.png\"") != std::string::npos);

  // The screenshot of the page.
  const std::string bytes = cli::slurp(png);
  CHECK(bytes.rfind("\x89PNG\r\n\x1a\n", 0) == 0);
  CHECK(bytes.size() > 20000);  // a page with figures, not a blank one
}
