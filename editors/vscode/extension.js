// Starts `cbl lsp` (LSP over stdio) for .cbl files. The grammar in syntaxes/ highlights without it.
const vscode = require("vscode");
const { LanguageClient } = require("vscode-languageclient/node");

let client;

function activate(context) {
  const [command, ...args] = vscode.workspace.getConfiguration("cbl").get("server.command");
  client = new LanguageClient(
    "cbl",
    "cbl language server",
    { command, args },
    { documentSelector: [{ scheme: "file", language: "cbl" }] }
  );
  context.subscriptions.push(client);
  return client.start();
}

function deactivate() {
  return client ? client.stop() : undefined;
}

module.exports = { activate, deactivate };
