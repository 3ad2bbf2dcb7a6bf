// Builds the page into dist/, which `graincal serve --web web/dist` serves at /. In development
// (`npm run dev`) the API is proxied to a server on 127.0.0.1:8080. The form reads the lab spec's
// fields from ../contract/openapi.json, so the repository root is served too.
import { defineConfig } from "vite";

export default defineConfig({
  base: "./",
  build: { outDir: "dist", emptyOutDir: true, target: "es2022", reportCompressedSize: true },
  server: { proxy: { "/api": "http://127.0.0.1:8080" }, fs: { allow: [".."] } },
  test: { include: ["test/**/*.test.js"], environment: "node" },
});
