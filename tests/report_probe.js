// Injected into a copy of the Snakemake report by tests/test_report.py: shows every result
// as a reader would (the report app's own setView / showResultInfo), records what the
// browser rendered (each image's decoded size and share of opaque pixels, the tables of each
// HTML page, whether the caption is on screen) and appends it to the DOM as JSON, in a pre
// element "probe".
window.addEventListener("load", async () => {
  const wait = (ms) => new Promise((done) => setTimeout(done, ms));
  const text = (html) => new DOMParser().parseFromString(html, "text/html").body.textContent;
  const squash = (s) => s.replace(/\s+/g, " ").trim();
  const decode = (uri) => {
    const [head, data] = uri.split(",", 2);
    const bytes = Uint8Array.from(atob(data), (c) => c.charCodeAt(0));
    return head.endsWith(";base64") ? new TextDecoder().decode(bytes) : decodeURIComponent(data);
  };
  const out = {};
  try {
    for (let i = 0; i < 100 && typeof app === "undefined"; i++) {
      await wait(100);  // React renders the app (and sets the global app) asynchronously
    }
    for (const [path, entry] of Object.entries(results)) {
      const rec = {mime: entry.mime_type, caption: squash(text(entry.caption))};
      if (entry.mime_type.startsWith("image/")) {
        app.setView({content: "img", contentPath: entry.data_uri, resultPath: path});
        let img;
        for (let i = 0; i < 100 && !(img && img.complete); i++) {
          await wait(100);
          img = Array.from(document.images).find((el) => el.src === entry.data_uri);
        }
        rec.width = img ? img.naturalWidth : 0;
        rec.height = img ? img.naturalHeight : 0;
        rec.opaque = 0;  // share of decoded pixels drawn: a truncated PNG leaves the rest clear
        if (rec.width > 0) {
          const canvas = document.createElement("canvas");
          canvas.width = rec.width;
          canvas.height = rec.height;
          const context = canvas.getContext("2d");
          context.drawImage(img, 0, 0);
          const alpha = context.getImageData(0, 0, rec.width, rec.height).data;
          let drawn = 0;
          for (let i = 3; i < alpha.length; i += 4) drawn += alpha[i] === 255;
          rec.opaque = drawn / (alpha.length / 4);
        }
      } else {
        app.setView({content: "html", contentPath: entry.data_uri, resultPath: path});
        await wait(300);
        rec.iframe = document.querySelector("#app iframe") !== null;
        const page = new DOMParser().parseFromString(decode(entry.data_uri), "text/html");
        rec.tables = Array.from(page.querySelectorAll("table"), (t) => [t.id, t.rows.length]);
      }
      app.showResultInfo(path);
      await wait(300);
      rec.caption_shown = rec.caption.length > 0
        && squash(document.body.innerText).includes(rec.caption.slice(0, 80));
      out[path] = rec;
    }
  } catch (err) {
    out.error = String(err);
  }
  const pre = document.createElement("pre");
  pre.id = "probe";
  pre.textContent = JSON.stringify(out);
  document.body.appendChild(pre);
});
