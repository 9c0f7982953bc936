package ua.lab4.gles.desktop

import java.io.ByteArrayOutputStream
import java.io.PrintStream
import ua.lab4.gles.cli.Cli
import ua.lab4.gles.desktop.shots.ShotRequest
import ua.lab4.gles.desktop.shots.ShotsCommand

/** What [Cli.parse] did with a command line: its exit code (null: the tool would run), stdout and stderr. */
class CliResult(val exitCode: Int?, val stdout: String, val stderr: String)

/** Parses [args] into [tool] in this JVM, as the tool's `main` would, capturing what it prints. */
fun parseCli(tool: Cli.Tool, vararg args: String): CliResult {
    val out = ByteArrayOutputStream()
    val err = ByteArrayOutputStream()
    val code = Cli.parse(tool, arrayOf(*args), PrintStream(out, true, "UTF-8"), PrintStream(err, true, "UTF-8"))
    return CliResult(code, out.toString("UTF-8"), err.toString("UTF-8"))
}

/** The [ShotRequest] `./lab4 shots` makes of [args]; fails the test when they are rejected. */
fun shotRequest(vararg args: String): ShotRequest {
    val command = ShotsCommand()
    val result = parseCli(command, *args)
    check(result.exitCode == null) { "rejected (${result.exitCode}): ${result.stderr}${result.stdout}" }
    return command.request()
}
