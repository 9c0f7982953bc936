@file:JvmName("ScreensMain")

package ua.lab4.gles.app.screens

import ua.lab4.gles.cli.Cli

/**
 * `./lab4 screens`, step 1 of 2, as a program: [PhoneScreensCommand] on the tools' one command-line convention
 * ([Cli]: `--help` on stdout with exit 0, a bad argument as one line on stderr with exit 2).
 */
fun main(args: Array<String>) = Cli.main(PhoneScreensCommand(), args)
