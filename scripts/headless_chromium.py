"""Headless Chromium through Selenium, for the viewer's browser test and benchmark.

Debian's chromium, chromium-driver and python3-selenium (scripts/install-deps.sh);
run with /usr/bin/python3. The browser runs headless as root with the flags that
work on a machine without a GPU, a sandbox or internet, and with the console and
network logs on. The driver starts in a process group of its own, so stop() ends
it and every browser it started, also when quitting fails.
"""
import json
import os
import shutil
import signal
import time

FLAGS = ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
         "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run")


def missing():
    """the programs not installed: chromium and chromedriver"""
    return [name for name in ("chromium", "chromedriver") if shutil.which(name) is None]


class Browser:
    def __init__(self, time_limit_s, window="1400,900", logs=True):
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
        opts = webdriver.ChromeOptions()
        opts.binary_location = shutil.which("chromium")
        self.logs = logs
        for a in FLAGS + ("--window-size=" + window,):
            opts.add_argument(a)
        if logs:  # problems() needs them; timing runs go without (DevTools then records every response)
            opts.set_capability("goog:loggingPrefs", {"browser": "ALL", "performance": "ALL"})
        self.service = Service(shutil.which("chromedriver"), popen_kw={"start_new_session": True})
        self.driver = None
        try:
            self.driver = webdriver.Chrome(service=self.service, options=opts)
            self.driver.set_page_load_timeout(max(5, int(time_limit_s)))
            self.driver.set_script_timeout(max(5, int(time_limit_s)))
        except Exception:
            self.stop()
            raise

    def stop(self):
        try:
            if self.driver is not None:
                self.driver.quit()
        except Exception:
            pass
        process = getattr(self.service, "process", None)
        if process is not None and process.poll() is None:
            try:
                os.killpg(process.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            process.wait(timeout=10)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.stop()

    def open(self, path):
        """navigates to file://path (the logs so far dropped); returns the URL and the wall seconds it took"""
        if self.logs:
            self.driver.get_log("performance")
            self.driver.get_log("browser")
        url = "file://" + os.path.abspath(path)
        start = time.monotonic()
        self.driver.get(url)
        return url, time.monotonic() - start

    def main_thread_cpu_s(self):
        """CPU seconds the page's main thread ran tasks since its navigation (DevTools' TaskDuration in
        thread time); call enable_cpu_metrics() once before the first open()"""
        metrics = self.driver.execute_cdp_cmd("Performance.getMetrics", {})["metrics"]
        return next(m["value"] for m in metrics if m["name"] == "TaskDuration")

    def enable_cpu_metrics(self):
        self.driver.execute_cdp_cmd("Performance.enable", {"timeDomain": "threadTicks"})

    def js(self, script, *args):
        return self.driver.execute_script(script, *args)

    def problems(self, url):
        """console errors, and requests for anything but `url`, since the last open()"""
        out = []
        for entry in self.driver.get_log("browser"):
            if entry.get("level") == "SEVERE":
                out.append("console error: " + str(entry.get("message")))
        for entry in self.driver.get_log("performance"):
            message = json.loads(entry["message"])["message"]
            if message.get("method") == "Network.requestWillBeSent":
                requested = message["params"]["request"]["url"]
                if requested != url:
                    out.append("request other than the page: " + requested)
        return out
