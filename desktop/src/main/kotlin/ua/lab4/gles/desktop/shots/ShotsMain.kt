@file:JvmName("ShotsMain")

package ua.lab4.gles.desktop.shots

import ua.lab4.gles.cli.Cli

/** `./lab4 shots`: [ShotsCommand]'s options into a [ShotRequest] for [renderShots]. */
fun main(args: Array<String>) = Cli.main(ShotsCommand(), args)
