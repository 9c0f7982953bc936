package ua.lab4.gles.desktop

import ua.lab4.gles.cli.Cli
import ua.lab4.gles.desktop.shots.ShotRequest
import ua.lab4.gles.desktop.shots.ShotsCommand

/** The [ShotRequest] `./lab4 shots` makes of [args]; fails the test when they are rejected. */
fun shotRequest(vararg args: String): ShotRequest {
    val command = ShotsCommand()
    val result = Cli.parseCaptured(command, *args)
    check(result.exitCode == null) { "rejected (${result.exitCode}): ${result.stderr}${result.stdout}" }
    return command.request()
}
