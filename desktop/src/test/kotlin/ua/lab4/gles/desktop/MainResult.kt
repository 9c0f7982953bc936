package ua.lab4.gles.desktop

import java.io.File
import java.util.concurrent.TimeUnit

/** What a command printed to stderr and how it ended. */
class MainResult(val exitCode: Int, val stderr: String)

/**
 * Runs [mainClass] with [args] in a fresh JVM on this test's classpath, as `./lab4` starts it (stdout discarded),
 * and waits up to a minute: for checking exit codes and error lines, which `exitProcess` keeps out of reach in-JVM.
 */
fun runMain(mainClass: String, vararg args: String): MainResult {
    val java = File(System.getProperty("java.home"), "bin/java").path
    val process = ProcessBuilder(java, "-cp", System.getProperty("java.class.path"), mainClass, *args)
        .redirectOutput(ProcessBuilder.Redirect.DISCARD)
        .start()
    val stderr = process.errorStream.bufferedReader().readText()
    check(process.waitFor(60, TimeUnit.SECONDS)) { "$mainClass did not end within 60 s" }
    return MainResult(process.exitValue(), stderr)
}
